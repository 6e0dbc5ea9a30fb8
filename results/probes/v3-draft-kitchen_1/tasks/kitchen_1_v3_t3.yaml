include: [_common.yaml]
id: kitchen_1_v3_t3
ego: {position: [0.75, 2.25], heading_deg: 180}
human: {position: [3.5, 1.5], heading_deg: 180}
instructions:
  clear: "Take the kettle and place it in the refrigerator. After that, pick up the bread and hold on to it."
  medium: "Please set the kettle in the refrigerator; after that, I'd like you to hold the bread."
  vague: "The thing I boil water in should be in the fridge. After that I'll need something for sandwiches, so please keep it in hand."
subgoals:
  - [Pick, Kettle]
  - [Put, Kettle, Fridge]
  - [Pick, Bread]
targets: {Kettle: kettle_1, Fridge: fridge_1, Bread: bread_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, cabinet_1], [OpenObject, cabinet_1],
              [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: kettle_1, in: fridge_1}
  - {object: bread_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Kettle]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [PutObject, fridge_1]]
  # [Pick, Bread]
  - [[GoToObject, bread_1], [PickupObject, bread_1]]
expert_steps: 45
notes: "Place, then hold another (Pick Kettle; Put Kettle Fridge; Pick Bread); before the ego starts the human shuts kettle_1 away in cabinet_1 (from countertop_2)."
