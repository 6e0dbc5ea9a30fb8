name: kitchen_1
category: kitchen
description: >-
  L-shaped kitchen, 5 x 4 m. A counter run along the north wall (fridge, counter with a microwave, sink, drawer
  unit, corner counter) turns down the east wall (stove, counter with a coffee machine, base cabinet). A dining
  table with three chairs stands in the middle, a shelf on the west wall.
rooms:
  - {name: kitchen, type: kitchen, min: [0, 0], max: [5, 4]}
furniture:
  # north run, backs to the north wall (yaw 0)
  - {id: fridge_1, category: Fridge, pos: [0.425, 3.59], yaw_deg: 0}
  - {id: countertop_1, category: CounterTop, pos: [1.55, 3.625], yaw_deg: 0, size_m: [1.5, 0.65, 0.92]}
  - {id: sink_1, category: Sink, pos: [2.75, 3.625], yaw_deg: 0, size_m: [0.9, 0.65, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [3.45, 3.625], yaw_deg: 0, size_m: [0.5, 0.65, 0.92]}
  - {id: countertop_2, category: CounterTop, pos: [4.325, 3.625], yaw_deg: 0, size_m: [1.25, 0.65, 0.92]}
  # east run, backs to the east wall (yaw 270: fronts face west)
  - {id: stove_1, category: StoveBurner, pos: [4.625, 2.925], yaw_deg: 270, size_m: [0.75, 0.65, 0.92]}
  - {id: countertop_3, category: CounterTop, pos: [4.625, 1.9], yaw_deg: 270, size_m: [1.3, 0.65, 0.92]}
  - {id: cabinet_1, category: Cabinet, pos: [4.625, 0.85], yaw_deg: 270, size_m: [0.8, 0.65, 0.92]}
  # appliances standing on the counters
  - {id: microwave_1, category: Microwave, pos: [1.05, 3.7], yaw_deg: 0, on: countertop_1}
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [4.72, 2.25], yaw_deg: 270, on: countertop_3}
  # dining area
  - {id: diningtable_1, category: DiningTable, pos: [2.0, 1.5]}
  - {id: chair_1, category: Chair, pos: [1.6, 0.75], yaw_deg: 180}
  - {id: chair_2, category: Chair, pos: [2.4, 0.75], yaw_deg: 180}
  - {id: chair_3, category: Chair, pos: [2.0, 2.25], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [0.225, 1.5], yaw_deg: 90}
  - {id: garbagecan_1, category: GarbageCan, pos: [3.85, 0.25]}
objects:
  - {id: apple_1, category: Apple, in: fridge_1, surface: shelf_2}
  - {id: egg_1, category: Egg, in: fridge_1, surface: shelf_1}
  - {id: lettuce_1, category: Lettuce, in: fridge_1}
  - {id: tomato_1, category: Tomato, in: microwave_1}
  - {id: bread_1, category: Bread, on: countertop_1, at: [0.3, 0.0]}
  - {id: knife_1, category: Knife, on: countertop_1, at: [0.5, -0.18]}
  - {id: dishsponge_1, category: DishSponge, in: sink_1}
  - {id: spoon_1, category: Spoon, in: drawer_1}
  - {id: butterknife_1, category: ButterKnife, in: drawer_1}
  - {id: kettle_1, category: Kettle, on: countertop_2}
  - {id: pot_1, category: Pot, on: stove_1}
  - {id: potato_1, category: Potato, on: countertop_3, at: [0.4, 0.0]}
  - {id: mug_1, category: Mug, on: coffeemachine_1}
  - {id: cup_1, category: Cup, in: cabinet_1}
  - {id: bowl_1, category: Bowl, in: cabinet_1}
  - {id: plate_1, category: Plate, on: diningtable_1, at: [-0.35, 0.0]}
  - {id: fork_1, category: Fork, on: plate_1}
  - {id: bowl_2, category: Bowl, on: diningtable_1, at: [0.3, 0.1]}
  - {id: apple_2, category: Apple, in: bowl_2}
  - {id: saltshaker_1, category: SaltShaker, on: diningtable_1, at: [0.0, 0.25]}
  - {id: peppershaker_1, category: PepperShaker, on: diningtable_1, at: [0.08, 0.25]}
  - {id: pan_1, category: Pan, on: shelf_1, surface: shelf_1}
lights:
  - {pos: [1.5, 2.0, 2.3]}
  - {pos: [3.75, 2.0, 2.3]}
ego_spawn: [1.0, 2.75, 0]
human_spawn: [3.5, 1.0, 90]
