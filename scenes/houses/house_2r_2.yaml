name: house_2r_2
category: house
description: "Generated house of 2 rooms, 52 m2 (hitmem scenes generate house --rooms 2 --seed 2): living room 5.25 x 4.5 m, kitchen 5.75 x 5 m; side by side, a door between them."
rooms:
  - {name: living_room, type: living_room, min: [0.0, 0.0], max: [5.25, 4.5]}
  - {name: kitchen, type: kitchen, min: [5.25, 0.0], max: [11.0, 5.0]}
doors:
  - {at: [5.25, 2.25], width_m: 1.0}
furniture:
  - {id: tvstand_1, category: TVStand, pos: [0.86, 0.285], yaw_deg: 180, size_m: [1.6, 0.45, 0.55]}
  - {id: television_1, category: Television, pos: [0.86, 0.185], yaw_deg: 180, on: tvstand_1}
  - {id: sofa_1, category: Sofa, pos: [1.06, 3.99], yaw_deg: 0, size_m: [2.0, 0.9, 0.85]}
  - {id: coffeetable_1, category: CoffeeTable, pos: [1.06, 2.49], yaw_deg: 0}
  - {id: sidetable_1, category: SideTable, pos: [2.36, 4.19], yaw_deg: 0}
  - {id: armchair_1, category: ArmChair, pos: [4.765, 3.96], yaw_deg: 270}
  - {id: shelf_1, category: Shelf, pos: [5.015, 1.06], yaw_deg: 270, size_m: [0.9, 0.35, 1.6]}
  - {id: cabinet_1, category: Cabinet, pos: [3.01, 4.19], yaw_deg: 0, size_m: [0.8, 0.5, 0.9]}
  - {id: dresser_1, category: Dresser, pos: [2.26, 0.31], yaw_deg: 180, size_m: [1.2, 0.5, 0.85]}
  - {id: sidetable_2, category: SideTable, pos: [0.31, 3.06], yaw_deg: 90}
  - {id: stove_1, category: StoveBurner, pos: [10.54, 4.615], yaw_deg: 0, size_m: [0.76, 0.65, 0.92]}
  - {id: countertop_1, category: CounterTop, pos: [9.91, 0.385], yaw_deg: 180, size_m: [1.0, 0.65, 0.92]}
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [10.21, 0.315], yaw_deg: 180, on: countertop_1}
  - {id: cabinet_2, category: Cabinet, pos: [9.76, 4.615], yaw_deg: 0, size_m: [0.8, 0.65, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [9.11, 4.615], yaw_deg: 0, size_m: [0.5, 0.65, 0.92]}
  - {id: sink_1, category: Sink, pos: [9.01, 0.385], yaw_deg: 180, size_m: [0.8, 0.65, 0.92]}
  - {id: countertop_2, category: CounterTop, pos: [8.06, 4.615], yaw_deg: 0, size_m: [1.6, 0.65, 0.92]}
  - {id: microwave_1, category: Microwave, pos: [7.56, 4.685], yaw_deg: 0, on: countertop_2}
  - {id: fridge_1, category: Fridge, pos: [6.885, 4.58], yaw_deg: 0}
  - {id: diningtable_1, category: DiningTable, pos: [8.25, 2.7], yaw_deg: 270, size_m: [1.4, 0.8, 0.76]}
  - {id: chair_1, category: Chair, pos: [7.57, 3.05], yaw_deg: 90}
  - {id: chair_2, category: Chair, pos: [7.57, 2.35], yaw_deg: 90}
  - {id: chair_3, category: Chair, pos: [8.93, 3.05], yaw_deg: 270}
  - {id: shelf_2, category: Shelf, pos: [5.485, 0.51], yaw_deg: 90, size_m: [0.9, 0.35, 1.6]}
  - {id: garbagecan_1, category: GarbageCan, pos: [10.78, 3.32], yaw_deg: 270}
objects:
  - {id: statue_1, category: Statue, on: shelf_1, surface: shelf_3, at: [0.25, 0.1]}
  - {id: newspaper_1, category: Newspaper, on: sidetable_1, surface: shelf, at: [0.0, -0.05]}
  - {id: watch_1, category: Watch, in: cabinet_1, surface: shelf, at: [0.0, 0.05]}
  - {id: cellphone_1, category: CellPhone, on: dresser_1, at: [-0.3, -0.1]}
  - {id: book_1, category: Book, on: coffeetable_1, surface: shelf, at: [0.3, 0.0]}
  - {id: vase_1, category: Vase, on: sidetable_2, surface: shelf, at: [-0.05, -0.05]}
  - {id: remotecontrol_1, category: RemoteControl, on: armchair_1, at: [0.1, -0.15]}
  - {id: pillow_1, category: Pillow, on: sofa_1, at: [-0.3, 0.0]}
  - {id: tissuebox_1, category: TissueBox, on: tvstand_1, surface: shelf, at: [0.05, -0.05]}
  - {id: keychain_1, category: KeyChain, on: sidetable_2, surface: top, at: [0.0, 0.15]}
  - {id: creditcard_1, category: CreditCard, on: dresser_1, at: [-0.2, -0.1]}
  - {id: cd_1, category: CD, in: cabinet_1, surface: inside, at: [0.25, 0.05]}
  - {id: spoon_1, category: Spoon, on: diningtable_1, at: [0.4, 0.15]}
  - {id: mug_1, category: Mug, on: shelf_2, surface: shelf_2, at: [0.15, 0.0]}
  - {id: spatula_1, category: Spatula, in: cabinet_2, surface: shelf, at: [-0.1, -0.1]}
  - {id: kettle_1, category: Kettle, in: fridge_1, surface: shelf_3, at: [0.15, -0.15]}
  - {id: knife_1, category: Knife, in: sink_1, at: [0.0, 0.05]}
  - {id: pan_1, category: Pan, on: countertop_2, at: [-0.25, -0.05]}
  - {id: bowl_1, category: Bowl, on: countertop_1, at: [-0.2, -0.05]}
  - {id: cup_1, category: Cup, in: microwave_1}
  - {id: tomato_1, category: Tomato, on: diningtable_1, at: [0.25, -0.1]}
  - {id: dishsponge_1, category: DishSponge, in: drawer_1, surface: drawer_1, at: [0.05, 0.05]}
  - {id: butterknife_1, category: ButterKnife, on: countertop_1, at: [-0.35, 0.05]}
  - {id: saltshaker_1, category: SaltShaker, on: countertop_2, at: [0.05, 0.0]}
  - {id: spoon_2, category: Spoon, in: mug_1}
lights:
  - {pos: [1.312, 2.25, 2.3]}
  - {pos: [3.938, 2.25, 2.3]}
  - {pos: [6.688, 2.5, 2.3]}
  - {pos: [9.562, 2.5, 2.3]}
ego_spawn: [4.75, 2.0, 180]
human_spawn: [7.5, 0.5, 90]
