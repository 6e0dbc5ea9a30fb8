name: house_2r_1
category: house
description: "Generated house of 2 rooms, 47 m2 (hitmem scenes generate house --rooms 2 --seed 1): living room 4.75 x 4.25 m, kitchen 6.25 x 4.25 m; side by side, a door between them."
rooms:
  - {name: living_room, type: living_room, min: [0.0, 0.0], max: [4.75, 4.25]}
  - {name: kitchen, type: kitchen, min: [4.75, 0.0], max: [11.0, 4.25]}
doors:
  - {at: [4.75, 2.5], width_m: 1.0}
furniture:
  - {id: tvstand_1, category: TVStand, pos: [0.66, 3.965], yaw_deg: 0, size_m: [1.2, 0.45, 0.55]}
  - {id: television_1, category: Television, pos: [0.66, 4.065], yaw_deg: 0, on: tvstand_1}
  - {id: sofa_1, category: Sofa, pos: [3.16, 0.51], yaw_deg: 180, size_m: [1.8, 0.9, 0.85]}
  - {id: coffeetable_1, category: CoffeeTable, pos: [3.16, 2.01], yaw_deg: 180}
  - {id: sidetable_1, category: SideTable, pos: [4.36, 0.31], yaw_deg: 180}
  - {id: armchair_1, category: ArmChair, pos: [1.71, 3.765], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [1.81, 0.235], yaw_deg: 180, size_m: [0.9, 0.35, 1.6]}
  - {id: cabinet_1, category: Cabinet, pos: [0.31, 2.41], yaw_deg: 90, size_m: [0.8, 0.5, 0.9]}
  - {id: dresser_1, category: Dresser, pos: [0.76, 0.31], yaw_deg: 180, size_m: [1.2, 0.5, 0.85]}
  - {id: sidetable_2, category: SideTable, pos: [0.31, 1.76], yaw_deg: 90}
  - {id: stove_1, category: StoveBurner, pos: [5.135, 0.94], yaw_deg: 90, size_m: [0.76, 0.65, 0.92]}
  - {id: sink_1, category: Sink, pos: [5.135, 3.66], yaw_deg: 90, size_m: [0.9, 0.65, 0.92]}
  - {id: countertop_1, category: CounterTop, pos: [10.16, 0.385], yaw_deg: 180, size_m: [1.0, 0.65, 0.92]}
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [9.86, 0.315], yaw_deg: 180, on: countertop_1}
  - {id: countertop_2, category: CounterTop, pos: [10.615, 2.21], yaw_deg: 270, size_m: [1.4, 0.65, 0.92]}
  - {id: microwave_1, category: Microwave, pos: [10.685, 1.81], yaw_deg: 270, on: countertop_2}
  - {id: cabinet_2, category: Cabinet, pos: [9.26, 0.385], yaw_deg: 180, size_m: [0.8, 0.65, 0.92]}
  - {id: fridge_1, category: Fridge, pos: [8.485, 0.42], yaw_deg: 180}
  - {id: drawer_1, category: Drawer, pos: [10.615, 3.21], yaw_deg: 270, size_m: [0.6, 0.65, 0.92]}
  - {id: diningtable_1, category: DiningTable, pos: [7.75, 2.4], yaw_deg: 90, size_m: [1.4, 0.8, 0.76]}
  - {id: chair_1, category: Chair, pos: [8.43, 2.05], yaw_deg: 270}
  - {id: chair_2, category: Chair, pos: [8.43, 2.75], yaw_deg: 270}
  - {id: chair_3, category: Chair, pos: [7.07, 2.75], yaw_deg: 90}
  - {id: shelf_2, category: Shelf, pos: [6.71, 4.015], yaw_deg: 0, size_m: [0.9, 0.35, 1.6]}
objects:
  - {id: keychain_1, category: KeyChain, on: coffeetable_1, surface: top, at: [0.15, 0.15]}
  - {id: vase_1, category: Vase, on: sidetable_2, surface: shelf, at: [0.05, 0.1]}
  - {id: cd_1, category: CD, in: cabinet_1, surface: shelf, at: [-0.15, -0.15]}
  - {id: book_1, category: Book, on: dresser_1, at: [0.25, -0.1]}
  - {id: newspaper_1, category: Newspaper, on: tvstand_1, surface: shelf, at: [0.0, 0.05]}
  - {id: watch_1, category: Watch, on: sidetable_1, surface: top, at: [0.1, 0.0]}
  - {id: pillow_1, category: Pillow, on: sofa_1, at: [-0.15, 0.0]}
  - {id: creditcard_1, category: CreditCard, on: shelf_1, surface: shelf_1, at: [0.0, -0.05]}
  - {id: candle_1, category: Candle, on: coffeetable_1, surface: shelf, at: [0.2, 0.15]}
  - {id: box_1, category: Box, on: armchair_1, at: [0.0, -0.05]}
  - {id: cellphone_1, category: CellPhone, on: sofa_1, at: [0.4, 0.1]}
  - {id: laptop_1, category: Laptop, on: sidetable_1, surface: shelf, at: [0.0, 0.0]}
  - {id: statue_1, category: Statue, on: dresser_1, at: [-0.2, 0.1]}
  - {id: remotecontrol_1, category: RemoteControl, in: cabinet_1, surface: shelf, at: [0.2, 0.15]}
  - {id: tissuebox_1, category: TissueBox, on: sidetable_2, surface: shelf, at: [0.0, -0.05]}
  - {id: creditcard_2, category: CreditCard, in: box_1, at: [-0.05, -0.05]}
  - {id: tomato_1, category: Tomato, on: shelf_2, surface: shelf_3, at: [0.15, -0.05]}
  - {id: potato_1, category: Potato, in: fridge_1, surface: shelf_2, at: [0.05, -0.15]}
  - {id: cup_1, category: Cup, in: microwave_1}
  - {id: knife_1, category: Knife, in: drawer_1, surface: drawer_0, at: [-0.05, -0.15]}
  - {id: mug_1, category: Mug, on: coffeemachine_1}
  - {id: egg_1, category: Egg, on: countertop_2, at: [-0.4, 0.15]}
  - {id: bread_1, category: Bread, in: sink_1, at: [-0.1, 0.0]}
  - {id: peppershaker_1, category: PepperShaker, in: cabinet_2, surface: inside, at: [-0.1, -0.05]}
  - {id: spatula_1, category: Spatula, on: diningtable_1, at: [0.35, 0.2]}
  - {id: spoon_1, category: Spoon, on: countertop_1, at: [0.35, 0.2]}
  - {id: butterknife_1, category: ButterKnife, in: sink_1, at: [0.05, -0.05]}
  - {id: fork_1, category: Fork, on: shelf_2, surface: shelf_3, at: [-0.3, 0.1]}
  - {id: bowl_1, category: Bowl, on: diningtable_1, at: [-0.25, 0.05]}
  - {id: knife_2, category: Knife, in: mug_1}
lights:
  - {pos: [1.188, 2.125, 2.3]}
  - {pos: [3.562, 2.125, 2.3]}
  - {pos: [6.312, 2.125, 2.3]}
  - {pos: [9.438, 2.125, 2.3]}
ego_spawn: [4.25, 2.0, 180]
human_spawn: [9.25, 3.5, 180]
