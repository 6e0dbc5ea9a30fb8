name: bedroom_3
category: bedroom
description: >-
  Large bedroom, 5.5 x 5 m. A double bed with its head on the north wall between two side tables; a desk with a
  chair on the west wall and a drawer chest in the north-west corner; a dresser on the south wall; an armchair in
  the south-east corner; a shelf on the east wall; a laundry hamper and a garbage can by the south wall.
rooms:
  - {name: bedroom, type: bedroom, min: [0, 0], max: [5.5, 5]}
furniture:
  - {id: bed_1, category: Bed, pos: [2.75, 3.875], yaw_deg: 0}
  - {id: sidetable_1, category: SideTable, pos: [1.6, 4.65]}
  - {id: sidetable_2, category: SideTable, pos: [3.9, 4.65]}
  - {id: desk_1, category: Desk, pos: [0.375, 1.75], yaw_deg: 90}
  - {id: chair_1, category: Chair, pos: [0.95, 1.75], yaw_deg: 270}
  - {id: drawer_1, category: Drawer, pos: [0.275, 4.5], yaw_deg: 90}
  - {id: dresser_1, category: Dresser, pos: [2.75, 0.3], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [5.275, 2.5], yaw_deg: 270}
  - {id: armchair_1, category: ArmChair, pos: [4.85, 0.475], yaw_deg: 180}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [0.3, 0.3], yaw_deg: 180}
  - {id: garbagecan_1, category: GarbageCan, pos: [1.4, 0.25]}
  - {id: floorlamp_1, category: FloorLamp, pos: [5.2, 4.6]}
  - {id: painting_1, category: Painting, pos: [2.75, 4.93], yaw_deg: 0}
objects:
  - {id: pillow_1, category: Pillow, on: bed_1, at: [-0.38, 0.7]}
  - {id: pillow_2, category: Pillow, on: bed_1, at: [0.38, 0.7]}
  - {id: book_1, category: Book, on: bed_1, at: [0.2, -0.4]}
  - {id: alarmclock_1, category: AlarmClock, on: sidetable_1}
  - {id: cellphone_1, category: CellPhone, on: sidetable_2}
  - {id: laptop_1, category: Laptop, on: desk_1, at: [-0.3, 0.0]}
  - {id: pen_1, category: Pen, on: desk_1, at: [0.3, 0.0]}
  - {id: pencil_1, category: Pencil, in: drawer_1}
  - {id: creditcard_1, category: CreditCard, in: drawer_1}
  - {id: teddybear_1, category: TeddyBear, on: armchair_1}
  - {id: basketball_1, category: BasketBall, on: shelf_1, at: [0.25, 0.0], surface: shelf_1}
  - {id: book_2, category: Book, on: shelf_1, at: [-0.2, 0.0], surface: shelf_2}
  - {id: box_1, category: Box, on: dresser_1, at: [-0.3, 0.0]}
  - {id: cd_1, category: CD, in: box_1, at: [0.08, 0.0]}
  - {id: keychain_1, category: KeyChain, in: box_1, at: [-0.1, 0.0]}
  - {id: watch_1, category: Watch, on: dresser_1, at: [0.3, 0.0]}
  - {id: cloth_1, category: Cloth, in: laundryhamper_1}
lights:
  - {pos: [1.75, 2.5, 2.3]}
  - {pos: [3.75, 2.5, 2.3]}
ego_spawn: [2.75, 1.75, 90]
human_spawn: [4.5, 3.5, 180]
