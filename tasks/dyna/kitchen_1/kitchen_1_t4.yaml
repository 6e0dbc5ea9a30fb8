include: [_common.yaml]
id: kitchen_1_t4
ego: {position: [1.5, 2.5], heading_deg: 0}
human: {position: [3.25, 0.75], heading_deg: 180}
instructions:
  clear: "Open the cabinet, pick up the kettle, put it in the cabinet, and close the cabinet."
  medium: "Can you put the kettle away in the cabinet and close it afterwards?"
  vague: "The thing I boil water in should be kept in the cabinet, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, Kettle]
  - [Put, Kettle, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, Kettle: kettle_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, stove_1], [PutObject, stove_1]]
    seen_in_expert_run: true
goal:
  - {object: kettle_1, in: cabinet_1}
  - {object: cabinet_1, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_1], [CloseObject, cabinet_1]]
expert_steps: 25
notes: "Open, put in, close (Open Cabinet; Pick Kettle; Put Kettle Cabinet; Close Cabinet); before the ego starts the human shifts kettle_1 a short way, from countertop_2 to stove_1."
