include: [_common.yaml]
id: house_4r_0_v5_t1
ego: {position: [5.0, 4.0], heading_deg: 0}
human: {position: [2.25, 10.5], heading_deg: 180}
instructions:
  clear: "Open the drawer next to the refrigerator in the kitchen, then pick up the dish sponge and put it in the drawer. Leave the drawer open."
  medium: "Could you open the drawer next to the fridge in the kitchen and put the dish sponge inside? You can leave it open."
  vague: "I'd like the thing I scrub dishes with in the drawer next to the fridge in the kitchen, and leave it open so I can check on it."
subgoals:
  - [Open, Drawer]
  - [Pick, DishSponge]
  - [Put, DishSponge, Drawer]
targets: {Drawer: drawer_1, DishSponge: dishsponge_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: dishsponge_1
    actions: [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1], [GoToObject, sidetable_1],
              [PutObject, sidetable_1]]
    seen_in_expert_run: false
goal:
  - {object: dishsponge_1, in: Drawer}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, DishSponge]
  - [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 135
notes: "Open and put in (Open Drawer; Pick DishSponge; Put DishSponge Drawer); before the ego starts the human carries dishsponge_1 from countertop_2 in the kitchen to sidetable_1 in the living room."
