name: kitchen_2
category: kitchen
description: >-
  Galley kitchen with a dining nook, 6 x 3.5 m. Two parallel counter runs face each other across a 2 m aisle:
  fridge, counter with a microwave, sink and a base cabinet along the north wall; cabinet, stove, counter with a
  coffee machine and a drawer unit along the south wall. The east end holds a dining table with two chairs and
  a shelf.
rooms:
  - {name: kitchen, type: kitchen, min: [0, 0], max: [6, 3.5]}
furniture:
  # north run (yaw 0: fronts face south)
  - {id: fridge_1, category: Fridge, pos: [0.425, 3.09], yaw_deg: 0}
  - {id: countertop_1, category: CounterTop, pos: [1.55, 3.125], yaw_deg: 0, size_m: [1.5, 0.65, 0.92]}
  - {id: sink_1, category: Sink, pos: [2.75, 3.125], yaw_deg: 0, size_m: [0.9, 0.65, 0.92]}
  - {id: cabinet_2, category: Cabinet, pos: [3.6, 3.125], yaw_deg: 0, size_m: [0.8, 0.65, 0.92]}
  # south run (yaw 180: fronts face north)
  - {id: cabinet_1, category: Cabinet, pos: [0.45, 0.375], yaw_deg: 180, size_m: [0.8, 0.65, 0.92]}
  - {id: stove_1, category: StoveBurner, pos: [1.225, 0.375], yaw_deg: 180, size_m: [0.75, 0.65, 0.92]}
  - {id: countertop_2, category: CounterTop, pos: [2.5, 0.375], yaw_deg: 180, size_m: [1.8, 0.65, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [3.65, 0.375], yaw_deg: 180, size_m: [0.5, 0.65, 0.92]}
  # appliances on the counters
  - {id: microwave_1, category: Microwave, pos: [2.0, 3.2], yaw_deg: 0, on: countertop_1}
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [3.15, 0.3], yaw_deg: 180, on: countertop_2}
  # dining nook
  - {id: diningtable_1, category: DiningTable, pos: [5.0, 1.5], yaw_deg: 90}
  - {id: chair_1, category: Chair, pos: [4.3, 1.5], yaw_deg: 90}
  - {id: chair_2, category: Chair, pos: [5.7, 1.5], yaw_deg: 270}
  - {id: shelf_1, category: Shelf, pos: [5.05, 3.275], yaw_deg: 0}
  - {id: garbagecan_1, category: GarbageCan, pos: [4.35, 0.25]}
objects:
  - {id: apple_1, category: Apple, in: fridge_1}
  - {id: tomato_1, category: Tomato, in: fridge_1, surface: shelf_2}
  - {id: bowl_1, category: Bowl, in: fridge_1, surface: shelf_1}
  - {id: egg_1, category: Egg, in: bowl_1}
  - {id: bread_1, category: Bread, on: countertop_1, at: [-0.4, 0.0]}
  - {id: potato_1, category: Potato, in: sink_1}
  - {id: cup_1, category: Cup, in: cabinet_2}
  - {id: plate_1, category: Plate, in: cabinet_1}
  - {id: pan_1, category: Pan, on: stove_1, at: [0.0, -0.15]}
  - {id: kettle_1, category: Kettle, on: stove_1, at: [0.0, 0.17]}
  - {id: knife_1, category: Knife, on: countertop_2, at: [0.3, 0.0]}
  - {id: saltshaker_1, category: SaltShaker, on: countertop_2, at: [0.65, 0.1]}
  - {id: mug_1, category: Mug, on: coffeemachine_1}
  - {id: fork_1, category: Fork, in: drawer_1}
  - {id: spatula_1, category: Spatula, in: drawer_1}
  - {id: bowl_2, category: Bowl, on: diningtable_1, at: [0.0, 0.25]}
  - {id: apple_2, category: Apple, in: bowl_2}
  - {id: plate_2, category: Plate, on: diningtable_1, at: [0.0, -0.25]}
  - {id: butterknife_1, category: ButterKnife, on: plate_2}
  - {id: pot_1, category: Pot, on: shelf_1, surface: shelf_1}
lights:
  - {pos: [1.75, 1.75, 2.3]}
  - {pos: [4.75, 1.75, 2.3]}
ego_spawn: [2.0, 1.75, 0]
human_spawn: [5.0, 2.75, 270]
