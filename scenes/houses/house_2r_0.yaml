name: house_2r_0
category: house
description: "Generated house of 2 rooms, 51 m2 (hitmem scenes generate house --rooms 2 --seed 0): living room 6.75 x 4 m, kitchen 5.75 x 4.25 m; side by side, a door between them."
rooms:
  - {name: living_room, type: living_room, min: [0.0, 0.0], max: [6.75, 4.0]}
  - {name: kitchen, type: kitchen, min: [6.75, 0.0], max: [12.5, 4.25]}
doors:
  - {at: [6.75, 0.75], width_m: 1.0}
furniture:
  - {id: tvstand_1, category: TVStand, pos: [4.91, 0.285], yaw_deg: 180, size_m: [1.6, 0.45, 0.55]}
  - {id: television_1, category: Television, pos: [4.91, 0.185], yaw_deg: 180, on: tvstand_1}
  - {id: sofa_1, category: Sofa, pos: [1.61, 3.49], yaw_deg: 0, size_m: [1.8, 0.9, 0.85]}
  - {id: coffeetable_1, category: CoffeeTable, pos: [1.61, 1.99], yaw_deg: 0}
  - {id: sidetable_1, category: SideTable, pos: [0.41, 3.69], yaw_deg: 0}
  - {id: armchair_1, category: ArmChair, pos: [2.96, 3.515], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [6.515, 3.36], yaw_deg: 270, size_m: [0.9, 0.35, 1.6]}
  - {id: cabinet_1, category: Cabinet, pos: [6.44, 2.51], yaw_deg: 270, size_m: [0.8, 0.5, 0.9]}
  - {id: dresser_1, category: Dresser, pos: [4.01, 3.69], yaw_deg: 0, size_m: [1.2, 0.5, 0.85]}
  - {id: sidetable_2, category: SideTable, pos: [6.44, 1.86], yaw_deg: 270}
  - {id: countertop_1, category: CounterTop, pos: [12.115, 2.86], yaw_deg: 270, size_m: [1.6, 0.65, 0.92]}
  - {id: microwave_1, category: Microwave, pos: [12.185, 2.36], yaw_deg: 270, on: countertop_1}
  - {id: cabinet_2, category: Cabinet, pos: [12.115, 1.66], yaw_deg: 270, size_m: [0.8, 0.65, 0.92]}
  - {id: sink_1, category: Sink, pos: [12.115, 0.86], yaw_deg: 270, size_m: [0.8, 0.65, 0.92]}
  - {id: fridge_1, category: Fridge, pos: [7.17, 1.835], yaw_deg: 90}
  - {id: countertop_2, category: CounterTop, pos: [7.135, 2.81], yaw_deg: 90, size_m: [1.2, 0.65, 0.92]}
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [7.065, 3.21], yaw_deg: 90, on: countertop_2}
  - {id: stove_1, category: StoveBurner, pos: [8.14, 0.385], yaw_deg: 180, size_m: [0.76, 0.65, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [7.135, 3.66], yaw_deg: 90, size_m: [0.5, 0.65, 0.92]}
  - {id: diningtable_1, category: DiningTable, pos: [9.35, 2.3], yaw_deg: 0, size_m: [1.2, 0.8, 0.76]}
  - {id: chair_1, category: Chair, pos: [9.05, 1.62], yaw_deg: 180}
  - {id: chair_2, category: Chair, pos: [9.65, 1.62], yaw_deg: 180}
  - {id: chair_3, category: Chair, pos: [9.05, 2.98], yaw_deg: 0}
  - {id: chair_4, category: Chair, pos: [9.65, 2.98], yaw_deg: 0}
  - {id: shelf_2, category: Shelf, pos: [9.01, 0.235], yaw_deg: 180, size_m: [0.9, 0.35, 1.6]}
  - {id: countertop_3, category: CounterTop, pos: [10.41, 0.385], yaw_deg: 180, size_m: [1.0, 0.65, 0.92]}
  - {id: garbagecan_1, category: GarbageCan, pos: [10.77, 4.03], yaw_deg: 0}
objects:
  - {id: box_1, category: Box, on: sidetable_1, surface: shelf, at: [0.0, 0.0]}
  - {id: cd_1, category: CD, on: sofa_1, at: [0.1, 0.1]}
  - {id: pillow_1, category: Pillow, on: armchair_1, at: [0.0, 0.0]}
  - {id: book_1, category: Book, on: tvstand_1, surface: shelf, at: [-0.05, 0.0]}
  - {id: cellphone_1, category: CellPhone, on: sidetable_2, surface: top, at: [-0.1, 0.1]}
  - {id: watch_1, category: Watch, on: coffeetable_1, surface: top, at: [0.0, 0.05]}
  - {id: candle_1, category: Candle, on: dresser_1, at: [-0.45, 0.0]}
  - {id: remotecontrol_1, category: RemoteControl, in: cabinet_1, surface: inside, at: [-0.1, -0.15]}
  - {id: keychain_1, category: KeyChain, on: shelf_1, surface: shelf_0, at: [-0.3, -0.05]}
  - {id: vase_1, category: Vase, on: tvstand_1, surface: top, at: [-0.35, 0.05]}
  - {id: statue_1, category: Statue, on: coffeetable_1, surface: shelf, at: [0.25, 0.1]}
  - {id: newspaper_1, category: Newspaper, on: sofa_1, at: [-0.2, 0.05]}
  - {id: creditcard_1, category: CreditCard, on: sidetable_1, surface: top, at: [-0.1, 0.2]}
  - {id: watch_2, category: Watch, in: box_1, at: [0.05, 0.0]}
  - {id: lettuce_1, category: Lettuce, on: countertop_2, at: [-0.45, 0.2]}
  - {id: plate_1, category: Plate, in: microwave_1}
  - {id: kettle_1, category: Kettle, on: diningtable_1, at: [0.45, -0.1]}
  - {id: pan_1, category: Pan, in: fridge_1, surface: shelf_2, at: [0.0, -0.05]}
  - {id: potato_1, category: Potato, on: shelf_2, surface: shelf_3, at: [0.25, -0.05]}
  - {id: peppershaker_1, category: PepperShaker, on: countertop_3, at: [-0.15, -0.1]}
  - {id: spatula_1, category: Spatula, in: sink_1, at: [-0.05, 0.0]}
  - {id: pot_1, category: Pot, on: countertop_1, at: [0.6, -0.1]}
  - {id: dishsponge_1, category: DishSponge, in: drawer_1, surface: drawer_2, at: [0.1, -0.1]}
  - {id: egg_1, category: Egg, on: countertop_3, at: [0.2, 0.1]}
  - {id: mug_1, category: Mug, in: cabinet_2, surface: inside, at: [-0.3, -0.05]}
  - {id: cup_1, category: Cup, on: coffeemachine_1}
  - {id: apple_1, category: Apple, on: diningtable_1, at: [0.45, 0.05]}
  - {id: spoon_1, category: Spoon, in: mug_1}
lights:
  - {pos: [1.688, 2.0, 2.3]}
  - {pos: [5.062, 2.0, 2.3]}
  - {pos: [8.188, 2.125, 2.3]}
  - {pos: [11.062, 2.125, 2.3]}
ego_spawn: [0.5, 1.5, 0]
human_spawn: [10.75, 2.25, 180]
