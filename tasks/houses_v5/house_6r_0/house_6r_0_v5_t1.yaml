include: [_common.yaml]
id: house_6r_0_v5_t1
ego: {position: [2.25, 3.0], heading_deg: 90}
human: {position: [2.5, 9.0], heading_deg: 270}
instructions:
  clear: "Open the cabinet next to the coffee machine in the kitchen, pick up the spatula, put it in the cabinet, and close the cabinet."
  medium: "Can you put the spatula away in the cabinet next to the coffee machine in the kitchen and close it afterwards?"
  vague: "The pancake flipper should be kept in the cabinet next to the coffee machine in the kitchen, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, Spatula]
  - [Put, Spatula, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_2, Spatula: spatula_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: spatula_1
    actions: [[GoToObject, spatula_1], [PickupObject, spatula_1], [GoToObject, sink_2], [PutObject, sink_2]]
    seen_in_expert_run: true
goal:
  - {object: spatula_1, in: Cabinet}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Spatula]
  - [[GoToObject, spatula_1], [PickupObject, spatula_1]]
  # [Put, Spatula, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 113
notes: "Open, put in, close (Open Cabinet; Pick Spatula; Put Spatula Cabinet; Close Cabinet); before the ego starts the human carries spatula_1 from countertop_2 in the kitchen to sink_2 in the bathroom."
