include: [_common.yaml]
id: house_4r_1_v5_t4
ego: {position: [2.25, 3.0], heading_deg: 0}
human: {position: [1.75, 7.25], heading_deg: 270}
instructions:
  clear: "First pick up the egg and place it in the refrigerator. Next, pick up the dish sponge and place it on the dresser next to the sofa in the living room."
  medium: "Please move the egg to the fridge, and after that the dish sponge to the dresser next to the sofa in the living room."
  vague: "Before I sit down, I'd like the egg for breakfast in the refrigerator and the thing I scrub dishes with on the dresser next to the couch in the living room."
subgoals:
  - [Pick, Egg]
  - [Put, Egg, Fridge]
  - [Pick, DishSponge]
  - [Put, DishSponge, Dresser]
targets: {Egg: egg_1, Fridge: fridge_1, DishSponge: dishsponge_1, Dresser: dresser_1}
external_agent:
  - trigger: {at_step: 24}
    kind: near_original
    object: dishsponge_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, dishsponge_1],
              [PickupObject, dishsponge_1], [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, cabinet_2],
              [OpenObject, cabinet_2], [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: true
goal:
  - {object: egg_1, in: fridge_1}
  - {object: dishsponge_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, Egg]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [PutObject, fridge_1]]
  # [Pick, DishSponge]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 85
notes: "Two placements (Pick Egg; Put Egg Fridge; Pick DishSponge; Put DishSponge Dresser); at ego step 24 the human shifts dishsponge_1 a short way, from drawer_1 to cabinet_2."
