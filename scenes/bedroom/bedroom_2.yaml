name: bedroom_2
category: bedroom
description: >-
  Compact bedroom, 4.5 x 4 m. The bed's head is on the west wall with a side table on each side; a shelf and a
  garbage can on the north wall; a desk with a chair in the north-east; a dresser on the south wall and a
  laundry hamper on the east wall.
rooms:
  - {name: bedroom, type: bedroom, min: [0, 0], max: [4.5, 4]}
furniture:
  - {id: bed_1, category: Bed, pos: [1.075, 2.0], yaw_deg: 90}
  - {id: sidetable_1, category: SideTable, pos: [0.3, 3.3]}
  - {id: sidetable_2, category: SideTable, pos: [0.3, 0.7]}
  - {id: desk_1, category: Desk, pos: [4.125, 3.25], yaw_deg: 270}
  - {id: chair_1, category: Chair, pos: [3.55, 3.25], yaw_deg: 90}
  - {id: dresser_1, category: Dresser, pos: [3.3, 0.3], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [1.5, 3.775], yaw_deg: 0}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [4.2, 1.2], yaw_deg: 270}
  - {id: garbagecan_1, category: GarbageCan, pos: [2.5, 3.75]}
objects:
  - {id: pillow_1, category: Pillow, on: bed_1, at: [0.0, 0.7]}
  - {id: teddybear_1, category: TeddyBear, on: bed_1, at: [0.4, 0.0]}
  - {id: baseballbat_1, category: BaseballBat, on: bed_1, at: [-0.25, -0.35]}
  - {id: alarmclock_1, category: AlarmClock, on: sidetable_1, at: [-0.1, 0.0]}
  - {id: watch_1, category: Watch, on: sidetable_1, at: [0.12, 0.0]}
  - {id: book_1, category: Book, on: sidetable_2}
  - {id: laptop_1, category: Laptop, on: desk_1, at: [-0.3, 0.0]}
  - {id: pencil_1, category: Pencil, on: desk_1, at: [0.3, 0.0]}
  - {id: box_1, category: Box, on: dresser_1, at: [-0.3, 0.0]}
  - {id: creditcard_1, category: CreditCard, in: box_1}
  - {id: cellphone_1, category: CellPhone, on: dresser_1, at: [0.3, 0.0]}
  - {id: cd_1, category: CD, on: shelf_1, at: [0.2, 0.0], surface: shelf_1}
  - {id: book_2, category: Book, on: shelf_1, at: [-0.2, 0.0], surface: shelf_2}
  - {id: cloth_1, category: Cloth, in: laundryhamper_1}
lights:
  - {pos: [1.5, 2.0, 2.3]}
  - {pos: [3.25, 2.0, 2.3]}
ego_spawn: [2.75, 2.0, 180]
human_spawn: [1.5, 3.25, 270]
