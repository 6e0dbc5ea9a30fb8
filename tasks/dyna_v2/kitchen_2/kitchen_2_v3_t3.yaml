include: [_common.yaml]
id: kitchen_2_v3_t3
ego: {position: [2.5, 1.25], heading_deg: 270}
human: {position: [5.0, 2.5], heading_deg: 180}
instructions:
  clear: "Pick up the kettle and put it on the shelf, then pick up the egg and keep holding it."
  medium: "Please set the kettle on the shelf; after that, I'd like you to hold the egg."
  vague: "The thing I boil water in should be on the shelf. After that I'll need something to fry for breakfast, so please keep it in hand."
subgoals:
  - [Pick, Kettle]
  - [Put, Kettle, Shelf]
  - [Pick, Egg]
targets: {Kettle: kettle_1, Shelf: shelf_1, Egg: egg_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: egg_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: false
goal:
  - {object: kettle_1, "on": shelf_1}
  - {object: egg_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Egg]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1]]
expert_steps: 36
notes: "Place, then hold another (Pick Kettle; Put Kettle Shelf; Pick Egg); before the ego starts the human shuts egg_1 away in fridge_1 (from bowl_1)."
