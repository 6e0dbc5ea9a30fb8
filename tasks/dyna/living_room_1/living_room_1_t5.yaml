include: [_common.yaml]
id: living_room_1_t5
ego: {position: [1.5, 1.25], heading_deg: 0}
human: {position: [4.5, 3.25], heading_deg: 90}
instructions:
  clear: "Take the statue and place it on the side table next to the floor lamp. After that, pick up the cell phone and hold on to it."
  medium: "Please set the statue on the side table next to the floor lamp; after that, I'd like you to hold my phone."
  vague: "Once the little sculpture is on the side table next to the floor lamp, could you hold on to something to make calls with for me?"
subgoals:
  - [Pick, Statue]
  - [Put, Statue, SideTable]
  - [Pick, CellPhone]
targets: {Statue: statue_1, SideTable: sidetable_2, CellPhone: cellphone_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: statue_1, "on": sidetable_2}
  - {object: cellphone_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
  # [Pick, CellPhone]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
expert_steps: 45
notes: "Place, then hold another (Pick Statue; Put Statue SideTable; Pick CellPhone); after sub-goal 1 the human shuts cellphone_1 away in box_1 (from ottoman_1)."
