name: gen_kitchen_2
category: kitchen
description: "Generated kitchen, 4.75 x 4 m (hitmem scenes generate kitchen --seed 2). east wall: shelf; middle: dining table with 3 chairs; north wall: counter top with a microwave, counter top with a coffee machine, garbage can; west wall: sink, stove burner, cabinet, refrigerator, drawer."
rooms:
  - {name: kitchen, type: kitchen, min: [0.0, 0.0], max: [4.75, 4.0]}
furniture:
  - {id: sink_1, category: Sink, pos: [0.385, 0.61], yaw_deg: 90, size_m: [0.9, 0.65, 0.92]}
  - {id: stove_1, category: StoveBurner, pos: [0.385, 1.44], yaw_deg: 90, size_m: [0.76, 0.65, 0.92]}
  - {id: cabinet_1, category: Cabinet, pos: [0.385, 2.26], yaw_deg: 90, size_m: [0.8, 0.65, 0.92]}
  - {id: fridge_1, category: Fridge, pos: [0.42, 3.035], yaw_deg: 90}
  - {id: countertop_1, category: CounterTop, pos: [2.51, 3.615], yaw_deg: 0, size_m: [1.6, 0.65, 0.92]}
  - {id: microwave_1, category: Microwave, pos: [2.01, 3.685], yaw_deg: 0, on: countertop_1}
  - {id: drawer_1, category: Drawer, pos: [0.385, 3.66], yaw_deg: 90, size_m: [0.5, 0.65, 0.92]}
  - {id: countertop_2, category: CounterTop, pos: [3.81, 3.615], yaw_deg: 0, size_m: [1.0, 0.65, 0.92]}
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [4.11, 3.685], yaw_deg: 0, on: countertop_2}
  - {id: diningtable_1, category: DiningTable, pos: [2.5, 1.6], yaw_deg: 90, size_m: [1.6, 0.9, 0.76]}
  - {id: chair_1, category: Chair, pos: [3.23, 1.2], yaw_deg: 270}
  - {id: chair_2, category: Chair, pos: [3.23, 2.0], yaw_deg: 270}
  - {id: chair_3, category: Chair, pos: [1.77, 2.0], yaw_deg: 90}
  - {id: shelf_1, category: Shelf, pos: [4.515, 1.01], yaw_deg: 270, size_m: [0.9, 0.35, 1.6]}
  - {id: garbagecan_1, category: GarbageCan, pos: [4.47, 3.78], yaw_deg: 0}
objects:
  - {id: apple_1, category: Apple, on: diningtable_1, at: [-0.35, -0.3]}
  - {id: butterknife_1, category: ButterKnife, in: cabinet_1, surface: inside, at: [-0.05, -0.15]}
  - {id: lettuce_1, category: Lettuce, on: shelf_1, surface: shelf_0, at: [-0.1, 0.0]}
  - {id: spoon_1, category: Spoon, in: sink_1, at: [-0.15, -0.1]}
  - {id: egg_1, category: Egg, on: countertop_2, at: [0.2, -0.2]}
  - {id: pot_1, category: Pot, in: fridge_1, surface: shelf_3, at: [0.1, -0.15]}
  - {id: kettle_1, category: Kettle, on: stove_1, at: [0.2, -0.1]}
  - {id: knife_1, category: Knife, on: countertop_1, at: [0.5, -0.05]}
  - {id: bowl_1, category: Bowl, in: microwave_1}
  - {id: saltshaker_1, category: SaltShaker, in: drawer_1, surface: drawer_0, at: [0.0, -0.1]}
  - {id: spatula_1, category: Spatula, in: sink_1, at: [0.05, 0.1]}
  - {id: cup_1, category: Cup, on: coffeemachine_1}
  - {id: tomato_1, category: Tomato, on: diningtable_1, at: [-0.55, -0.05]}
  - {id: egg_2, category: Egg, in: pot_1}
lights:
  - {pos: [1.188, 2.0, 2.3]}
  - {pos: [3.562, 2.0, 2.3]}
ego_spawn: [4.25, 2.25, 180]
human_spawn: [1.5, 1.0, 90]
