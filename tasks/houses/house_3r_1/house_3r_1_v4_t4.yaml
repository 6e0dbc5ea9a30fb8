include: [_common.yaml]
id: house_3r_1_v4_t4
ego: {position: [2.25, 3.5], heading_deg: 180}
human: {position: [3.5, 7.25], heading_deg: 270}
instructions:
  clear: "Pick up the salt shaker and put it in the cabinet next to the refrigerator in the kitchen, then pick up the dish sponge from the plate in the kitchen and keep holding it."
  medium: "Please set the salt shaker in the cabinet next to the fridge in the kitchen; after that, I'd like you to hold the dish sponge from the plate in the kitchen."
  vague: "Once the salt is in the cabinet next to the fridge in the kitchen, could you hold on to something to scrub the dishes with from the plate for me?"
subgoals:
  - [Pick, SaltShaker]
  - [Put, SaltShaker, Cabinet]
  - [Pick, DishSponge]
targets: {SaltShaker: saltshaker_1, Cabinet: cabinet_2, DishSponge: dishsponge_2}
external_agent:
  - trigger: {at_step: 19}
    kind: moved_receptacle
    object: dishsponge_2
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, plate_1], [PickupObject, plate_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: true
goal:
  - {object: saltshaker_1, in: Cabinet}
  - {object: dishsponge_2, held: true}
expert:  # one block per sub-goal
  # [Pick, SaltShaker]
  - [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [PutObject, cabinet_2]]
  # [Pick, DishSponge]
  - [[GoToObject, dishsponge_2], [PickupObject, dishsponge_2]]
expert_steps: 71
notes: "Place, then hold another (Pick SaltShaker; Put SaltShaker Cabinet; Pick DishSponge); at ego step 19 the human carries plate_1 (with dishsponge_2) from fridge_1 to shelf_2."
