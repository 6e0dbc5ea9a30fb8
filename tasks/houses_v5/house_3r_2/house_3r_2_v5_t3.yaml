include: [_common.yaml]
id: house_3r_2_v5_t3
ego: {position: [1.5, 4.0], heading_deg: 270}
human: {position: [2.25, 7.75], heading_deg: 270}
instructions:
  clear: "Open the cabinet next to the ottoman in the living room, pick up the cell phone, put it in the cabinet, and close the cabinet."
  medium: "Please store the phone in the cabinet next to the ottoman in the living room; you'll have to open it first, and shut it when you're done."
  vague: "My phone should be kept in the cabinet next to the ottoman in the living room, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, CellPhone]
  - [Put, CellPhone, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, CellPhone: cellphone_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, sidetable_4],
              [PutObject, sidetable_4]]
    seen_in_expert_run: true
goal:
  - {object: cellphone_1, in: Cabinet}
  - {object: cabinet_1, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_1], [CloseObject, cabinet_1]]
expert_steps: 95
notes: "Open, put in, close (Open Cabinet; Pick CellPhone; Put CellPhone Cabinet; Close Cabinet); before the ego starts the human carries cellphone_1 from sidetable_2 in the living room to sidetable_4 in the bedroom."
