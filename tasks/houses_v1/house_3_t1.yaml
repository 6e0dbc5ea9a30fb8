id: house_3_t1
benchmark_version: 1
scene: house_3
category: house
ego: {position: [1.75, 3.25], heading_deg: 0}
human: {position: [7.0, 0.75], heading_deg: 90}
instructions:
  clear: "Open the cabinet, pick up the pot, and put it in the cabinet; leave the cabinet open."
  medium: "Please put the pot in the cabinet and leave the cabinet open."
  vague: "The soup pot needs to go in the cabinet; just leave the cabinet open afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, Pot]
  - [Put, Pot, Cabinet]
targets: {Cabinet: cabinet_1, Pot: pot_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: pot_1, in: cabinet_1}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 56
notes: "Open and put in (Open Cabinet; Pick Pot; Put Pot Cabinet); before the ego starts the human carries pot_1 from stove_1 in the kitchen to shelf_1 in the living room."
