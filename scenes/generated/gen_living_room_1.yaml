name: gen_living_room_1
category: living_room
description: "Generated living room, 5.25 x 5.25 m (hitmem scenes generate living_room --seed 1). middle: sofa with a coffee table and 1 side table; north wall: armchair; south wall: shelf; west wall: tv stand with a television, cabinet, dresser."
rooms:
  - {name: living_room, type: living_room, min: [0.0, 0.0], max: [5.25, 5.25]}
furniture:
  - {id: tvstand_1, category: TVStand, pos: [0.285, 4.06], yaw_deg: 90, size_m: [1.2, 0.45, 0.55]}
  - {id: television_1, category: Television, pos: [0.185, 4.06], yaw_deg: 90, on: tvstand_1}
  - {id: sofa_1, category: Sofa, pos: [3.1, 2.5], yaw_deg: 270, size_m: [2.2, 0.9, 0.85]}
  - {id: coffeetable_1, category: CoffeeTable, pos: [1.6, 2.5], yaw_deg: 270}
  - {id: sidetable_1, category: SideTable, pos: [3.3, 1.1], yaw_deg: 270}
  - {id: armchair_1, category: ArmChair, pos: [4.46, 4.765], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [5.015, 0.51], yaw_deg: 270, size_m: [0.9, 0.35, 1.6]}
  - {id: cabinet_1, category: Cabinet, pos: [0.31, 1.51], yaw_deg: 90, size_m: [0.8, 0.5, 0.9]}
  - {id: dresser_1, category: Dresser, pos: [0.31, 2.86], yaw_deg: 90, size_m: [1.2, 0.5, 0.85]}
objects:
  - {id: keychain_1, category: KeyChain, on: shelf_1, surface: shelf_3, at: [0.35, -0.05]}
  - {id: statue_1, category: Statue, on: tvstand_1, surface: top, at: [0.15, 0.0]}
  - {id: pillow_1, category: Pillow, on: sofa_1, at: [-0.4, 0.0]}
  - {id: cellphone_1, category: CellPhone, on: sidetable_1, surface: shelf, at: [-0.1, 0.05]}
  - {id: laptop_1, category: Laptop, in: cabinet_1, surface: inside, at: [-0.15, -0.05]}
  - {id: creditcard_1, category: CreditCard, on: armchair_1, at: [0.1, 0.15]}
  - {id: box_1, category: Box, on: dresser_1, at: [0.4, 0.0]}
  - {id: newspaper_1, category: Newspaper, on: coffeetable_1, surface: shelf, at: [0.25, 0.05]}
  - {id: book_1, category: Book, on: sofa_1, at: [0.75, 0.05]}
  - {id: vase_1, category: Vase, on: dresser_1, at: [-0.15, 0.0]}
  - {id: tissuebox_1, category: TissueBox, on: sidetable_1, surface: top, at: [0.05, -0.05]}
  - {id: cd_1, category: CD, on: armchair_1, at: [-0.15, 0.1]}
  - {id: remotecontrol_1, category: RemoteControl, on: shelf_1, surface: shelf_1, at: [0.3, 0.1]}
  - {id: watch_1, category: Watch, on: tvstand_1, surface: shelf, at: [0.1, 0.0]}
  - {id: candle_1, category: Candle, on: coffeetable_1, surface: top, at: [-0.45, -0.05]}
  - {id: watch_2, category: Watch, in: box_1, at: [0.05, 0.0]}
lights:
  - {pos: [1.312, 2.625, 2.3]}
  - {pos: [3.938, 2.625, 2.3]}
ego_spawn: [2.0, 3.75, 270]
human_spawn: [4.0, 1.75, 180]
