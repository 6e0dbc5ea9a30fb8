include: [_common.yaml]
id: house_8r_1_v5_t1
ego: {position: [5.25, 2.25], heading_deg: 270}
human: {position: [1.75, 6.5], heading_deg: 0}
instructions:
  clear: "Open the cabinet next to the refrigerator in the kitchen, pick up the mug, put it in the cabinet, and close the cabinet."
  medium: "Can you put my mug away in the cabinet next to the refrigerator in the kitchen and close it afterwards?"
  vague: "My coffee mug should be kept in the cabinet next to the fridge in the kitchen, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, Mug]
  - [Put, Mug, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_2, Mug: mug_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: mug_1
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, shelf_4], [PutObject, shelf_4]]
    seen_in_expert_run: false
goal:
  - {object: mug_1, in: Cabinet}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 168
notes: "Open, put in, close (Open Cabinet; Pick Mug; Put Mug Cabinet; Close Cabinet); before the ego starts the human carries mug_1 from countertop_1 in the kitchen to shelf_4 in the bathroom."
