id: house_2_t2
benchmark_version: 1
scene: house_2
category: house
ego: {position: [2.75, 2.75], heading_deg: 270}
human: {position: [7.0, 0.75], heading_deg: 270}
instructions:
  clear: "Pick up the egg and place it on the plate. Then pick up the plate and set it on the coffee table."
  medium: "Please put the egg on the plate, and then move the plate to the coffee table."
  vague: "When you tidy up, the egg for breakfast goes on the plate; then the plate can go on the coffee table."
subgoals:
  - [Pick, Egg]
  - [Put, Egg, Plate]
  - [Pick, Plate]
  - [Put, Plate, CoffeeTable]
targets: {Plate: plate_1, Egg: egg_1, CoffeeTable: coffeetable_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: egg_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: false
  - trigger: {after_subgoal: 1}
    kind: other_room
    object: plate_1
    actions: [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, plate_1], [PickupObject, plate_1],
              [GoToObject, cabinet_1], [CloseObject, cabinet_1], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: egg_1, "on": plate_1}
  - {object: plate_1, "on": coffeetable_1}
expert:  # one block per sub-goal
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Plate]
  - [[GoToObject, plate_1], [PutObject, plate_1]]
  # [Pick, Plate]
  - [[GoToObject, plate_1], [PickupObject, plate_1]]
  # [Put, Plate, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
expert_steps: 41
notes: "Nest into a movable receptacle and carry it (Pick Egg; Put Egg Plate; Pick Plate; Put Plate CoffeeTable); before the ego starts the human carries egg_1 from fridge_1 in the kitchen to sidetable_1 in the living room; after sub-goal 1 the human carries plate_1 from cabinet_1 in the kitchen to sidetable_2 in the living room."
