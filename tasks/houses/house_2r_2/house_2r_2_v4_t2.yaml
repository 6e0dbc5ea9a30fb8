include: [_common.yaml]
id: house_2r_2_v4_t2
ego: {position: [5.25, 2.0], heading_deg: 270}
human: {position: [7.75, 1.0], heading_deg: 0}
instructions:
  clear: "First pick up the mug and place it on the coffee machine. Next, pick up the dish sponge and place it on the shelf next to the dining table in the kitchen."
  medium: "Please move the mug to the coffee maker, and after that the sponge to the shelf next to the dining table in the kitchen."
  vague: "Things are all over the place in the kitchen. My coffee mug should be on the coffee maker, and I'd like the thing I scrub dishes with on the shelf next to the dining table in the kitchen too."
subgoals:
  - [Pick, Mug]
  - [Put, Mug, CoffeeMachine]
  - [Pick, DishSponge]
  - [Put, DishSponge, Shelf]
targets: {Mug: mug_1, CoffeeMachine: coffeemachine_1, DishSponge: dishsponge_1, Shelf: shelf_2}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: dishsponge_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, dishsponge_1],
              [PickupObject, dishsponge_1], [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, cabinet_2],
              [OpenObject, cabinet_2], [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: false
goal:
  - {object: mug_1, "on": coffeemachine_1}
  - {object: dishsponge_1, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, CoffeeMachine]
  - [[GoToObject, coffeemachine_1], [PutObject, coffeemachine_1]]
  # [Pick, DishSponge]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, Shelf]
  - [[GoToObject, shelf_2], [PutObject, shelf_2]]
expert_steps: 63
notes: "Two placements (Pick Mug; Put Mug CoffeeMachine; Pick DishSponge; Put DishSponge Shelf); after sub-goal 1 the human shifts dishsponge_1 a short way, from drawer_1 to cabinet_2."
