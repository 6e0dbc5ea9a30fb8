include: [_common.yaml]
id: living_room_1_v3_t5
ego: {position: [1.25, 0.75], heading_deg: 270}
human: {position: [4.5, 3.25], heading_deg: 180}
instructions:
  clear: "Pick up the laptop and put it on the side table next to the floor lamp, then pick up the statue and keep holding it."
  medium: "Could you put the laptop on the side table next to the floor lamp and then grab the statue for me?"
  vague: "My computer should be on the side table next to the floor lamp. After that I'll need a small sculpture, so please keep it in hand."
subgoals:
  - [Pick, Laptop]
  - [Put, Laptop, SideTable]
  - [Pick, Statue]
targets: {Laptop: laptop_1, SideTable: sidetable_2, Statue: statue_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: statue_1
    actions: [[GoToObject, statue_1], [PickupObject, statue_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: true
goal:
  - {object: laptop_1, "on": SideTable}
  - {object: statue_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
expert_steps: 36
notes: "Place, then hold another (Pick Laptop; Put Laptop SideTable; Pick Statue); after sub-goal 1 the human moves statue_1 from shelf_1 to tvstand_1."
