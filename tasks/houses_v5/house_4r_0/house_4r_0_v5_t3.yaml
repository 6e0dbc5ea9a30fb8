include: [_common.yaml]
id: house_4r_0_v5_t3
ego: {position: [6.0, 4.25], heading_deg: 0}
human: {position: [3.0, 10.0], heading_deg: 270}
instructions:
  clear: "Take the kettle and place it in the refrigerator. After that, pick up the butter knife and hold on to it."
  medium: "Please set the kettle in the refrigerator; after that, I'd like you to hold the butter knife."
  vague: "The thing I boil water in should be in the fridge. After that I'll need something to spread butter with, so please keep it in hand."
subgoals:
  - [Pick, Kettle]
  - [Put, Kettle, Fridge]
  - [Pick, ButterKnife]
targets: {Kettle: kettle_1, Fridge: fridge_1, ButterKnife: butterknife_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, shelf_3], [PutObject, shelf_3]]
    seen_in_expert_run: false
goal:
  - {object: kettle_1, in: fridge_1}
  - {object: butterknife_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [PutObject, fridge_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
expert_steps: 122
notes: "Place, then hold another (Pick Kettle; Put Kettle Fridge; Pick ButterKnife); before the ego starts the human carries kettle_1 from countertop_3 in the kitchen to shelf_3 in the bedroom."
