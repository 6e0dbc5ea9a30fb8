name: house_2
category: house
description: >-
  Two-room house for the scalability study. An L-shaped kitchen (5 x 4.5 m: counters, sink, stove and fridge on
  the north wall, cabinet, counter with a microwave and drawer unit on the west wall, coffee machine, dining
  table with chairs) opens east into a living room (6 x 4.5 m: sofa facing a TV stand with a television across a
  coffee table, side tables, armchair, dresser, shelf) through a door on their shared wall.
rooms:
  - {name: kitchen, type: kitchen, min: [0, 0], max: [5, 4.5]}
  - {name: living_room, type: living_room, min: [5, 0], max: [11, 4.5]}
doors:
  - {at: [5, 2], width_m: 1.0}  # kitchen <-> living_room
furniture:
  # kitchen
  - {id: countertop_1, category: CounterTop, pos: [0.8, 4.125], yaw_deg: 0, size_m: [1.5, 0.65, 0.92]}
  - {id: sink_1, category: Sink, pos: [2, 4.125], yaw_deg: 0, size_m: [0.9, 0.65, 0.92]}
  - {id: stove_1, category: StoveBurner, pos: [2.825, 4.125], yaw_deg: 0, size_m: [0.75, 0.65, 0.92]}
  - {id: countertop_2, category: CounterTop, pos: [3.7, 4.125], yaw_deg: 0, size_m: [1, 0.65, 0.92]}
  - {id: fridge_1, category: Fridge, pos: [4.575, 4.09], yaw_deg: 0}
  - {id: cabinet_1, category: Cabinet, pos: [0.375, 3.33], yaw_deg: 90, size_m: [0.8, 0.65, 0.92]}
  - {id: countertop_3, category: CounterTop, pos: [0.375, 2.18], yaw_deg: 90, size_m: [1.5, 0.65, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [0.375, 1.18], yaw_deg: 90, size_m: [0.5, 0.65, 0.92]}
  - {id: microwave_1, category: Microwave, pos: [0.45, 2.65], yaw_deg: 90, on: countertop_3}
  - {id: coffeemachine_1, category: CoffeeMachine, pos: [3.45, 4.2], yaw_deg: 0, on: countertop_2}
  - {id: diningtable_1, category: DiningTable, pos: [2.6, 1.8], yaw_deg: 0}
  - {id: chair_1, category: Chair, pos: [2.2, 1], yaw_deg: 180}
  - {id: chair_2, category: Chair, pos: [3, 1], yaw_deg: 180}
  - {id: garbagecan_1, category: GarbageCan, pos: [4.7, 0.3], yaw_deg: 0}
  # living_room
  - {id: tvstand_1, category: TVStand, pos: [7.5, 0.275], yaw_deg: 180}
  - {id: television_1, category: Television, pos: [7.5, 0.2], yaw_deg: 180, on: tvstand_1}
  - {id: sofa_1, category: Sofa, pos: [7.5, 4], yaw_deg: 0}
  - {id: sidetable_1, category: SideTable, pos: [6.15, 4.15], yaw_deg: 0}
  - {id: sidetable_2, category: SideTable, pos: [8.85, 4.15], yaw_deg: 0}
  - {id: coffeetable_1, category: CoffeeTable, pos: [7.5, 2.25], yaw_deg: 0}
  - {id: armchair_1, category: ArmChair, pos: [10.525, 2.25], yaw_deg: 270}
  - {id: dresser_1, category: Dresser, pos: [10, 0.3], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [6.2, 0.225], yaw_deg: 180}
  - {id: houseplant_1, category: HousePlant, pos: [5.35, 4.15], yaw_deg: 0}
objects:
  # kitchen
  - {id: apple_1, category: Apple, in: fridge_1, surface: shelf_2}
  - {id: egg_1, category: Egg, in: fridge_1, surface: shelf_1}
  - {id: bread_1, category: Bread, on: countertop_1, at: [0.3, 0]}
  - {id: pot_1, category: Pot, on: stove_1}
  - {id: mug_1, category: Mug, on: coffeemachine_1}
  - {id: plate_1, category: Plate, in: cabinet_1}
  - {id: fork_1, category: Fork, in: drawer_1}
  - {id: dishsponge_1, category: DishSponge, in: sink_1}
  - {id: tomato_1, category: Tomato, in: microwave_1}
  - {id: knife_1, category: Knife, on: countertop_3, at: [-0.45, 0]}
  - {id: bowl_1, category: Bowl, on: diningtable_1, at: [0.3, 0]}
  - {id: apple_2, category: Apple, in: bowl_1}
  - {id: saltshaker_1, category: SaltShaker, on: diningtable_1, at: [-0.3, 0.1]}
  # living_room
  - {id: pillow_1, category: Pillow, on: sofa_1, at: [-0.5, 0]}
  - {id: remotecontrol_1, category: RemoteControl, on: coffeetable_1, at: [-0.3, 0]}
  - {id: newspaper_1, category: Newspaper, on: coffeetable_1, at: [0.25, 0]}
  - {id: laptop_1, category: Laptop, on: sofa_1, at: [0.45, 0]}
  - {id: box_1, category: Box, on: sidetable_1}
  - {id: keychain_1, category: KeyChain, in: box_1, at: [-0.1, 0]}
  - {id: creditcard_1, category: CreditCard, in: box_1, at: [0.08, 0]}
  - {id: watch_1, category: Watch, on: sidetable_2}
  - {id: vase_1, category: Vase, on: dresser_1, at: [0.3, 0]}
  - {id: statue_1, category: Statue, on: shelf_1, surface: shelf_2}
  - {id: book_1, category: Book, on: shelf_1, surface: shelf_1}
  - {id: pillow_2, category: Pillow, on: armchair_1}
lights:
  - {pos: [1.5, 2.25, 2.3]}
  - {pos: [3.75, 2.25, 2.3]}
  - {pos: [6.5, 2.25, 2.3]}
  - {pos: [9.5, 2.25, 2.3]}
ego_spawn: [2.5, 3.0, 0]
human_spawn: [7.0, 1.25, 0]
