name: gen_bedroom_1
category: bedroom
description: "Generated bedroom, 5.25 x 4 m (hitmem scenes generate bedroom --seed 1). east wall: dresser, drawer, garbage can; north wall: desk with a chair, shelf; south wall: armchair, house plant; west wall: bed between two side tables, laundry hamper."
rooms:
  - {name: bedroom, type: bedroom, min: [0.0, 0.0], max: [5.25, 4.0]}
furniture:
  - {id: bed_1, category: Bed, pos: [1.11, 2.36], yaw_deg: 90, size_m: [1.8, 2.1, 0.55]}
  - {id: sidetable_1, category: SideTable, pos: [0.31, 1.16], yaw_deg: 90}
  - {id: sidetable_2, category: SideTable, pos: [0.31, 3.56], yaw_deg: 90}
  - {id: desk_1, category: Desk, pos: [3.51, 3.64], yaw_deg: 0, size_m: [1.3, 0.6, 0.75]}
  - {id: chair_1, category: Chair, pos: [3.51, 3.07], yaw_deg: 180}
  - {id: dresser_1, category: Dresser, pos: [4.94, 0.66], yaw_deg: 270, size_m: [1.2, 0.5, 0.85]}
  - {id: shelf_1, category: Shelf, pos: [4.61, 3.765], yaw_deg: 0, size_m: [0.9, 0.35, 1.6]}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [0.26, 0.685], yaw_deg: 90}
  - {id: drawer_1, category: Drawer, pos: [4.965, 1.51], yaw_deg: 270}
  - {id: garbagecan_1, category: GarbageCan, pos: [5.03, 1.92], yaw_deg: 270}
  - {id: armchair_1, category: ArmChair, pos: [3.51, 0.485], yaw_deg: 180}
  - {id: houseplant_1, category: HousePlant, pos: [2.86, 0.26], yaw_deg: 180}
objects:
  - {id: pencil_1, category: Pencil, on: sidetable_2, surface: shelf, at: [0.05, 0.15]}
  - {id: laptop_1, category: Laptop, on: sidetable_1, surface: shelf, at: [0.0, 0.0]}
  - {id: baseballbat_1, category: BaseballBat, on: dresser_1, at: [-0.1, 0.15]}
  - {id: cloth_1, category: Cloth, in: drawer_1, surface: drawer_1, at: [-0.05, 0.0]}
  - {id: pen_1, category: Pen, on: shelf_1, surface: shelf_2, at: [0.0, 0.1]}
  - {id: box_1, category: Box, on: desk_1, at: [-0.15, -0.05]}
  - {id: keychain_1, category: KeyChain, on: armchair_1, at: [0.0, 0.05]}
  - {id: teddybear_1, category: TeddyBear, on: bed_1, at: [0.15, -0.45]}
  - {id: cd_1, category: CD, on: chair_1, at: [-0.05, 0.1]}
  - {id: alarmclock_1, category: AlarmClock, on: sidetable_1, surface: top, at: [0.15, 0.15]}
  - {id: watch_1, category: Watch, on: shelf_1, surface: shelf_3, at: [0.25, 0.0]}
  - {id: book_1, category: Book, on: sidetable_2, surface: shelf, at: [0.0, 0.0]}
  - {id: basketball_1, category: BasketBall, on: desk_1, at: [0.25, 0.05]}
  - {id: creditcard_1, category: CreditCard, on: dresser_1, at: [-0.45, -0.05]}
  - {id: cd_2, category: CD, in: box_1, at: [0.1, 0.05]}
lights:
  - {pos: [1.312, 2.0, 2.3]}
  - {pos: [3.938, 2.0, 2.3]}
ego_spawn: [1.5, 1.0, 0]
human_spawn: [3.0, 2.0, 180]
