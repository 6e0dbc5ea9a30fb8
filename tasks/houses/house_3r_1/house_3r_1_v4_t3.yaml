include: [_common.yaml]
id: house_3r_1_v4_t3
ego: {position: [1.5, 4.25], heading_deg: 90}
human: {position: [2.5, 7.25], heading_deg: 180}
instructions:
  clear: "Open the cabinet next to the refrigerator in the kitchen, pick up the kettle, and put it in the cabinet; leave the cabinet open."
  medium: "Please put the kettle in the cabinet next to the refrigerator in the kitchen and leave the cabinet open."
  vague: "I'd like the thing I boil water in in the cabinet next to the fridge in the kitchen, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, Kettle]
  - [Put, Kettle, Cabinet]
targets: {Cabinet: cabinet_2, Kettle: kettle_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, shelf_3], [PutObject, shelf_3]]
    seen_in_expert_run: false
goal:
  - {object: kettle_1, in: Cabinet}
  - {object: cabinet_2, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
expert_steps: 153
notes: "Open and put in (Open Cabinet; Pick Kettle; Put Kettle Cabinet); before the ego starts the human carries kettle_1 from stove_1 in the kitchen to shelf_3 in the bedroom."
