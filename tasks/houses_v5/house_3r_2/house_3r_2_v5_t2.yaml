include: [_common.yaml]
id: house_3r_2_v5_t2
ego: {position: [0.75, 3.75], heading_deg: 180}
human: {position: [2.0, 8.75], heading_deg: 180}
instructions:
  clear: "Open the cabinet next to the coffee machine in the kitchen, then pick up the kettle and put it in the cabinet. Leave the cabinet open."
  medium: "Please put the kettle in the cabinet next to the coffee machine in the kitchen and leave the cabinet open."
  vague: "I'd like the thing I boil water in in the cabinet next to the coffee machine in the kitchen, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, Kettle]
  - [Put, Kettle, Cabinet]
targets: {Cabinet: cabinet_2, Kettle: kettle_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: true
goal:
  - {object: kettle_1, in: Cabinet}
  - {object: cabinet_2, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Kettle]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
expert_steps: 64
notes: "Open and put in (Open Cabinet; Pick Kettle; Put Kettle Cabinet); after sub-goal 1 the human shifts kettle_1 a short way, from stove_1 to fridge_1."
