name: gen_bedroom_2
category: bedroom
description: "Generated bedroom, 5.75 x 3.75 m (hitmem scenes generate bedroom --seed 2). east wall: dresser, shelf, laundry hamper; south wall: desk with a chair, armchair; west wall: bed between two side tables."
rooms:
  - {name: bedroom, type: bedroom, min: [0.0, 0.0], max: [5.75, 3.75]}
furniture:
  - {id: bed_1, category: Bed, pos: [1.41, 2.665], yaw_deg: 0, size_m: [1.6, 2.05, 0.55]}
  - {id: sidetable_1, category: SideTable, pos: [0.31, 3.44], yaw_deg: 0}
  - {id: sidetable_2, category: SideTable, pos: [2.51, 3.44], yaw_deg: 0}
  - {id: desk_1, category: Desk, pos: [3.01, 0.385], yaw_deg: 180, size_m: [1.2, 0.65, 0.75]}
  - {id: chair_1, category: Chair, pos: [3.01, 0.98], yaw_deg: 0}
  - {id: dresser_1, category: Dresser, pos: [5.44, 3.06], yaw_deg: 270, size_m: [1.2, 0.5, 0.85]}
  - {id: shelf_1, category: Shelf, pos: [5.515, 2.01], yaw_deg: 270, size_m: [0.9, 0.35, 1.6]}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [5.49, 1.335], yaw_deg: 270}
  - {id: armchair_1, category: ArmChair, pos: [0.51, 0.485], yaw_deg: 180}
objects:
  - {id: cd_1, category: CD, on: dresser_1, at: [0.0, -0.1]}
  - {id: book_1, category: Book, on: sidetable_2, surface: shelf, at: [-0.05, -0.05]}
  - {id: alarmclock_1, category: AlarmClock, on: desk_1, at: [-0.15, -0.15]}
  - {id: basketball_1, category: BasketBall, on: bed_1, at: [-0.25, 0.2]}
  - {id: watch_1, category: Watch, on: chair_1, at: [0.0, -0.05]}
  - {id: box_1, category: Box, on: shelf_1, surface: shelf_1, at: [0.05, 0.0]}
  - {id: baseballbat_1, category: BaseballBat, on: sidetable_1, surface: shelf, at: [0.0, -0.05]}
  - {id: cloth_1, category: Cloth, in: laundryhamper_1, at: [0.0, 0.0]}
  - {id: pencil_1, category: Pencil, on: armchair_1, at: [0.05, 0.1]}
  - {id: pillow_1, category: Pillow, on: bed_1, at: [-0.05, 0.05]}
  - {id: keychain_1, category: KeyChain, on: dresser_1, at: [-0.25, -0.15]}
  - {id: creditcard_1, category: CreditCard, on: sidetable_1, surface: shelf, at: [-0.05, 0.0]}
  - {id: cellphone_1, category: CellPhone, on: shelf_1, surface: shelf_3, at: [0.1, 0.05]}
  - {id: pen_1, category: Pen, on: desk_1, at: [-0.15, 0.1]}
  - {id: laptop_1, category: Laptop, on: sidetable_2, surface: top, at: [0.0, 0.05]}
  - {id: cd_2, category: CD, in: box_1, at: [0.1, 0.05]}
lights:
  - {pos: [1.438, 1.875, 2.3]}
  - {pos: [4.312, 1.875, 2.3]}
ego_spawn: [4.25, 1.5, 180]
human_spawn: [3.0, 2.0, 0]
