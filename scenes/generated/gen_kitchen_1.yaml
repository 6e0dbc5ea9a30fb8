name: gen_kitchen_1
category: kitchen
description: "Generated kitchen, 5.75 x 5 m (hitmem scenes generate kitchen --seed 1). east wall: refrigerator, shelf; middle: dining table with 4 chairs; south wall: counter top with a coffee machine, counter top with a microwave, cabinet, drawer, stove burner; west wall: sink, garbage can."
rooms:
  - {name: kitchen, type: kitchen, min: [0.0, 0.0], max: [5.75, 5.0]}
furniture:
  - {id: countertop_1, category: CounterTop, pos: [5.06, 0.385], yaw_deg: 180, size_m: [1.2, 0.65, 0.92]}
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [5.46, 0.315], yaw_deg: 180, on: countertop_1}
  - {id: countertop_2, category: CounterTop, pos: [3.66, 0.385], yaw_deg: 180, size_m: [1.6, 0.65, 0.92]}
  - {id: microwave_1, category: Microwave, pos: [4.16, 0.315], yaw_deg: 180, on: countertop_2}
  - {id: cabinet_1, category: Cabinet, pos: [2.46, 0.385], yaw_deg: 180, size_m: [0.8, 0.65, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [1.81, 0.385], yaw_deg: 180, size_m: [0.5, 0.65, 0.92]}
  - {id: sink_1, category: Sink, pos: [0.385, 4.41], yaw_deg: 90, size_m: [0.8, 0.65, 0.92]}
  - {id: stove_1, category: StoveBurner, pos: [1.14, 0.385], yaw_deg: 180, size_m: [0.76, 0.65, 0.92]}
  - {id: fridge_1, category: Fridge, pos: [5.33, 4.435], yaw_deg: 270}
  - {id: diningtable_1, category: DiningTable, pos: [2.9, 2.7], yaw_deg: 180, size_m: [1.6, 0.9, 0.76]}
  - {id: chair_1, category: Chair, pos: [3.3, 3.43], yaw_deg: 0}
  - {id: chair_2, category: Chair, pos: [2.5, 3.43], yaw_deg: 0}
  - {id: chair_3, category: Chair, pos: [3.3, 1.97], yaw_deg: 180}
  - {id: chair_4, category: Chair, pos: [2.5, 1.97], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [5.515, 3.61], yaw_deg: 270, size_m: [0.9, 0.35, 1.6]}
  - {id: garbagecan_1, category: GarbageCan, pos: [0.22, 3.82], yaw_deg: 90}
objects:
  - {id: peppershaker_1, category: PepperShaker, on: shelf_1, surface: shelf_2, at: [-0.25, 0.1]}
  - {id: fork_1, category: Fork, in: cabinet_1, surface: inside, at: [0.0, 0.05]}
  - {id: saltshaker_1, category: SaltShaker, in: sink_1, at: [-0.05, 0.05]}
  - {id: butterknife_1, category: ButterKnife, in: drawer_1, surface: drawer_0, at: [0.0, -0.2]}
  - {id: tomato_1, category: Tomato, in: fridge_1, surface: shelf_0, at: [-0.1, -0.15]}
  - {id: egg_1, category: Egg, on: diningtable_1, at: [-0.35, 0.15]}
  - {id: pan_1, category: Pan, on: countertop_1, at: [-0.2, 0.1]}
  - {id: dishsponge_1, category: DishSponge, on: countertop_2, at: [-0.1, 0.1]}
  - {id: pot_1, category: Pot, on: stove_1, at: [0.15, -0.1]}
  - {id: knife_1, category: Knife, on: countertop_1, at: [0.15, -0.05]}
  - {id: potato_1, category: Potato, in: microwave_1}
  - {id: apple_1, category: Apple, on: shelf_1, surface: shelf_3, at: [0.35, -0.05]}
  - {id: apple_2, category: Apple, in: pot_1}
lights:
  - {pos: [1.438, 2.5, 2.3]}
  - {pos: [4.312, 2.5, 2.3]}
ego_spawn: [4.5, 2.0, 180]
human_spawn: [0.75, 3.0, 0]
