include: [_common.yaml]
id: living_room_2_t2
ego: {position: [6.0, 3.0], heading_deg: 90}
human: {position: [1.75, 4.75], heading_deg: 0}
instructions:
  clear: "Pick up the cell phone and place it in the box. Then pick up the box and set it on the dresser."
  medium: "Please put my phone in the box, and then move the box to the dresser."
  vague: "My phone should be kept in the box, and the box itself belongs on the dresser."
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, Box]
  - [Pick, Box]
  - [Put, Box, Dresser]
targets: {Box: box_1, CellPhone: cellphone_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: cellphone_1, in: box_1}
  - {object: box_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 58
notes: "Nest into a movable receptacle and carry it (Pick CellPhone; Put CellPhone Box; Pick Box; Put Box Dresser); after sub-goal 2 the human carries box_1 (with cellphone_1 in it) from ottoman_1 to shelf_1."
