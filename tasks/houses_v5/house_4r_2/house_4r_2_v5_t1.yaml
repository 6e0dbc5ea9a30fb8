include: [_common.yaml]
id: house_4r_2_v5_t1
ego: {position: [6.0, 3.25], heading_deg: 90}
human: {position: [2.5, 6.5], heading_deg: 270}
instructions:
  clear: "First pick up the pot and place it on the counter top next to the microwave in the kitchen. Next, pick up the dish sponge and place it on the dining table."
  medium: "Please move the pot to the counter top next to the microwave in the kitchen, and after that the dish sponge to the dining table."
  vague: "Things are all over the place in the kitchen. The soup pot should be on the counter top next to the microwave in the kitchen, and I'd like the thing I scrub dishes with on the dining table too."
subgoals:
  - [Pick, Pot]
  - [Put, Pot, CounterTop]
  - [Pick, DishSponge]
  - [Put, DishSponge, DiningTable]
targets: {Pot: pot_1, CounterTop: countertop_1, DishSponge: dishsponge_1, DiningTable: diningtable_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: pot_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, pot_1], [PickupObject, pot_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: pot_1, "on": CounterTop}
  - {object: dishsponge_1, "on": diningtable_1}
expert:  # one block per sub-goal
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, DishSponge]
  - [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
expert_steps: 37
notes: "Two placements (Pick Pot; Put Pot CounterTop; Pick DishSponge; Put DishSponge DiningTable); before the ego starts the human carries pot_1 from fridge_1 in the kitchen to shelf_1 in the living room."
