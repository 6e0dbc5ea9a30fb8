id: house_3_t2
benchmark_version: 1
scene: house_3
category: house
ego: {position: [3.25, 3.25], heading_deg: 0}
human: {position: [6.25, 1.25], heading_deg: 270}
instructions:
  clear: "Pick up the egg and put it in the pot, then pick up the pot and put it on the counter top next to the microwave in the kitchen."
  medium: "Could you drop the egg in the pot and carry the pot over to the counter next to the microwave in the kitchen?"
  vague: "When you tidy up, the egg for breakfast goes in the pot; then the pot can go on the counter next to the microwave in the kitchen."
subgoals:
  - [Pick, Egg]
  - [Put, Egg, Pot]
  - [Pick, Pot]
  - [Put, Pot, CounterTop]
targets: {Pot: pot_1, Egg: egg_1, CounterTop: countertop_3}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: egg_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, coffeetable_1],
              [PutObject, coffeetable_1]]
    seen_in_expert_run: true
  - trigger: {after_subgoal: 1}
    kind: other_room
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: true
goal:
  - {object: egg_1, in: pot_1}
  - {object: pot_1, "on": countertop_3}
expert:  # one block per sub-goal
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Pot]
  - [[GoToObject, pot_1], [PutObject, pot_1]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, CounterTop]
  - [[GoToObject, countertop_3], [PutObject, countertop_3]]
expert_steps: 132
notes: "Nest into a movable receptacle and carry it (Pick Egg; Put Egg Pot; Pick Pot; Put Pot CounterTop); before the ego starts the human carries egg_1 from fridge_1 in the kitchen to coffeetable_1 in the living room; after sub-goal 1 the human carries pot_1 from stove_1 in the kitchen to shelf_2 in the bedroom."
