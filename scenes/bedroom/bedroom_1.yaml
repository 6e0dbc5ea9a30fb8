name: bedroom_1
category: bedroom
description: >-
  Bedroom, 5 x 4.5 m. A double bed with its head on the north wall between two side tables; a desk and chair on
  the east wall; a dresser, a laundry hamper and a garbage can along the south wall; a shelf on the west wall.
rooms:
  - {name: bedroom, type: bedroom, min: [0, 0], max: [5, 4.5]}
furniture:
  - {id: bed_1, category: Bed, pos: [2.0, 3.425], yaw_deg: 0}
  - {id: sidetable_1, category: SideTable, pos: [0.9, 4.2]}
  - {id: sidetable_2, category: SideTable, pos: [3.1, 4.2]}
  - {id: desk_1, category: Desk, pos: [4.625, 1.5], yaw_deg: 270}
  - {id: chair_1, category: Chair, pos: [4.05, 1.5], yaw_deg: 90}
  - {id: dresser_1, category: Dresser, pos: [1.75, 0.3], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [0.225, 1.5], yaw_deg: 90}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [3.2, 0.3], yaw_deg: 180}
  - {id: garbagecan_1, category: GarbageCan, pos: [4.75, 0.35]}
  - {id: houseplant_1, category: HousePlant, pos: [4.6, 3.6]}
  - {id: painting_1, category: Painting, pos: [4.93, 2.8], yaw_deg: 270}
objects:
  - {id: pillow_1, category: Pillow, on: bed_1, at: [-0.38, 0.7]}
  - {id: pillow_2, category: Pillow, on: bed_1, at: [0.38, 0.7]}
  - {id: teddybear_1, category: TeddyBear, on: bed_1, at: [0.3, -0.4]}
  - {id: book_1, category: Book, on: bed_1, at: [-0.3, -0.2]}
  - {id: alarmclock_1, category: AlarmClock, on: sidetable_1}
  - {id: cellphone_1, category: CellPhone, on: sidetable_2}
  - {id: laptop_1, category: Laptop, on: desk_1, at: [-0.3, 0.0]}
  - {id: box_1, category: Box, on: desk_1, at: [0.35, 0.0]}
  - {id: pen_1, category: Pen, in: box_1, at: [0.0, -0.05]}
  - {id: pencil_1, category: Pencil, in: box_1, at: [0.0, 0.05]}
  - {id: book_2, category: Book, on: shelf_1, at: [-0.2, 0.0], surface: shelf_2}
  - {id: cd_1, category: CD, on: shelf_1, at: [0.2, 0.0], surface: shelf_2}
  - {id: basketball_1, category: BasketBall, on: dresser_1, at: [0.4, 0.0]}
  - {id: keychain_1, category: KeyChain, on: dresser_1, at: [-0.1, 0.0]}
  - {id: watch_1, category: Watch, on: dresser_1, at: [-0.4, 0.0]}
  - {id: cloth_1, category: Cloth, in: laundryhamper_1}
lights:
  - {pos: [2.0, 2.25, 2.3]}
  - {pos: [4.0, 2.25, 2.3]}
ego_spawn: [2.0, 1.5, 90]
human_spawn: [3.5, 3.0, 180]
