name: kitchen_3
category: kitchen
description: >-
  Island kitchen, 6 x 5 m. A long counter run on the north wall (corner counter with a coffee machine, base
  cabinet, stove, counter with a microwave, drawer unit, fridge) meets a run down the west wall (sink, counter).
  A 2 m island stands in the middle; a dining table with chairs and a shelf fill the south-east.
rooms:
  - {name: kitchen, type: kitchen, min: [0, 0], max: [6, 5]}
furniture:
  # north run (yaw 0); its west end is the corner counter under which the west run starts
  - {id: countertop_1, category: CounterTop, pos: [0.95, 4.625], yaw_deg: 0}
  - {id: cabinet_1, category: Cabinet, pos: [2.25, 4.625], yaw_deg: 0, size_m: [0.8, 0.65, 0.92]}
  - {id: stove_1, category: StoveBurner, pos: [3.025, 4.625], yaw_deg: 0, size_m: [0.75, 0.65, 0.92]}
  - {id: countertop_2, category: CounterTop, pos: [4.0, 4.625], yaw_deg: 0, size_m: [1.2, 0.65, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [4.85, 4.625], yaw_deg: 0, size_m: [0.5, 0.65, 0.92]}
  - {id: fridge_1, category: Fridge, pos: [5.475, 4.59], yaw_deg: 0}
  # west run (yaw 90: fronts face east)
  - {id: sink_1, category: Sink, pos: [0.375, 3.85], yaw_deg: 90, size_m: [0.9, 0.65, 0.92]}
  - {id: countertop_3, category: CounterTop, pos: [0.375, 2.65], yaw_deg: 90, size_m: [1.5, 0.65, 0.92]}
  # island
  - {id: countertop_4, category: CounterTop, pos: [2.75, 2.75], yaw_deg: 0, size_m: [2.0, 0.9, 0.92]}
  # appliances on the counters
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [1.6, 4.72], yaw_deg: 0, on: countertop_1}
  - {id: microwave_1, category: Microwave, pos: [4.3, 4.7], yaw_deg: 0, on: countertop_2}
  # dining area
  - {id: diningtable_1, category: DiningTable, pos: [4.75, 1.25]}
  - {id: chair_1, category: Chair, pos: [4.35, 0.55], yaw_deg: 180}
  - {id: chair_2, category: Chair, pos: [5.15, 0.55], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [5.775, 2.65], yaw_deg: 270}
  - {id: garbagecan_1, category: GarbageCan, pos: [0.25, 0.25]}
  - {id: painting_1, category: Painting, pos: [5.93, 3.65], yaw_deg: 270}
objects:
  - {id: apple_1, category: Apple, in: fridge_1}
  - {id: lettuce_1, category: Lettuce, in: fridge_1, surface: shelf_1}
  - {id: egg_1, category: Egg, in: fridge_1, surface: shelf_2}
  - {id: plate_1, category: Plate, in: cabinet_1}
  - {id: mug_1, category: Mug, in: cabinet_1}
  - {id: cup_1, category: Cup, on: coffeemachine_1}
  - {id: pot_1, category: Pot, on: stove_1, at: [0.0, 0.15]}
  - {id: pan_1, category: Pan, on: stove_1, at: [0.0, -0.15]}
  - {id: kettle_1, category: Kettle, on: countertop_2, at: [-0.35, 0.0]}
  - {id: potato_1, category: Potato, in: microwave_1}
  - {id: knife_1, category: Knife, in: drawer_1}
  - {id: spatula_1, category: Spatula, in: drawer_1}
  - {id: dishsponge_1, category: DishSponge, in: sink_1}
  - {id: soapbottle_1, category: SoapBottle, on: countertop_3, at: [0.5, 0.1]}
  - {id: bread_1, category: Bread, on: countertop_4, at: [-0.5, 0.0]}
  - {id: bowl_1, category: Bowl, on: countertop_4, at: [0.2, 0.0]}
  - {id: tomato_1, category: Tomato, in: bowl_1}
  - {id: plate_2, category: Plate, on: diningtable_1, at: [-0.3, 0.0]}
  - {id: fork_1, category: Fork, on: plate_2}
  - {id: saltshaker_1, category: SaltShaker, on: diningtable_1, at: [0.3, 0.1]}
  - {id: bowl_2, category: Bowl, on: shelf_1, surface: shelf_2}
  - {id: peppershaker_1, category: PepperShaker, on: shelf_1, surface: shelf_2}
lights:
  - {pos: [1.75, 3.0, 2.3]}
  - {pos: [4.5, 3.0, 2.3]}
  - {pos: [4.5, 1.25, 2.3]}
ego_spawn: [2.75, 1.5, 90]
human_spawn: [1.0, 1.0, 0]
