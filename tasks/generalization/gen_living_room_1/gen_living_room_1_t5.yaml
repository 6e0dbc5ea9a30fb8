include: [_common.yaml]
id: gen_living_room_1_t5
ego: {position: [1.75, 3.75], heading_deg: 180}
human: {position: [4.0, 2.0], heading_deg: 180}
instructions:
  clear: "Open the box. Then pick up the cell phone and put it inside the box. Finally, close the box."
  medium: "Can you put my cell phone away in the box and close it afterwards?"
  vague: "My phone should be kept in the box, and please don't leave the box open."
subgoals:
  - [Open, Box]
  - [Pick, CellPhone]
  - [Put, CellPhone, Box]
  - [Close, Box]
targets: {Box: box_1, CellPhone: cellphone_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: cellphone_1, in: box_1}
  - {object: box_1, open: false}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, CellPhone]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
  # [Close, Box]
  - [[GoToObject, box_1], [CloseObject, box_1]]
expert_steps: 18
notes: "Open, put in, close (Open Box; Pick CellPhone; Put CellPhone Box; Close Box); after sub-goal 1 the human shuts cellphone_1 away in cabinet_1 (from sidetable_1)."
