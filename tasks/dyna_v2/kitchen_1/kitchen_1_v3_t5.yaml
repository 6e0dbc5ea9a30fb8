include: [_common.yaml]
id: kitchen_1_v3_t5
ego: {position: [1.5, 2.25], heading_deg: 90}
human: {position: [3.75, 1.25], heading_deg: 90}
instructions:
  clear: "First pick up the dish sponge and place it in the cabinet. Next, pick up the pot and place it on the dining table."
  medium: "Please move the sponge to the cabinet, and after that the pot to the dining table."
  vague: "Things are all over the place in the kitchen. The thing I scrub dishes with should be in the cabinet, and I'd like the soup pot on the dining table too."
subgoals:
  - [Pick, DishSponge]
  - [Put, DishSponge, Cabinet]
  - [Pick, Pot]
  - [Put, Pot, DiningTable]
targets: {DishSponge: dishsponge_1, Cabinet: cabinet_1, Pot: pot_1, DiningTable: diningtable_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: dishsponge_1, in: cabinet_1}
  - {object: pot_1, "on": diningtable_1}
expert:  # one block per sub-goal
  # [Pick, DishSponge]
  - [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
expert_steps: 43
notes: "Two placements (Pick DishSponge; Put DishSponge Cabinet; Pick Pot; Put Pot DiningTable); after sub-goal 1 the human moves pot_1 from stove_1 to shelf_1."
