name: gen_living_room_2
category: living_room
description: "Generated living room, 6.75 x 5.25 m (hitmem scenes generate living_room --seed 2). east wall: sofa with a coffee table and 1 side table; north wall: side table; south wall: armchair, cabinet, dresser, shelf, house plant; west wall: tv stand with a television, shelf."
rooms:
  - {name: living_room, type: living_room, min: [0.0, 0.0], max: [6.75, 5.25]}
furniture:
  - {id: tvstand_1, category: TVStand, pos: [0.285, 4.21], yaw_deg: 90, size_m: [1.4, 0.45, 0.55]}
  - {id: television_1, category: Television, pos: [0.185, 4.21], yaw_deg: 90, on: tvstand_1}
  - {id: sofa_1, category: Sofa, pos: [6.24, 4.26], yaw_deg: 270, size_m: [1.8, 0.9, 0.85]}
  - {id: coffeetable_1, category: CoffeeTable, pos: [4.74, 4.26], yaw_deg: 270}
  - {id: sidetable_1, category: SideTable, pos: [6.44, 3.06], yaw_deg: 270}
  - {id: armchair_1, category: ArmChair, pos: [0.51, 0.485], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [0.235, 3.06], yaw_deg: 90, size_m: [0.9, 0.35, 1.6]}
  - {id: cabinet_1, category: Cabinet, pos: [1.36, 0.31], yaw_deg: 180, size_m: [0.8, 0.5, 0.9]}
  - {id: dresser_1, category: Dresser, pos: [2.36, 0.31], yaw_deg: 180, size_m: [1.2, 0.5, 0.85]}
  - {id: shelf_2, category: Shelf, pos: [3.36, 0.235], yaw_deg: 180, size_m: [0.8, 0.35, 1.6]}
  - {id: sidetable_2, category: SideTable, pos: [1.66, 4.94], yaw_deg: 0}
  - {id: houseplant_1, category: HousePlant, pos: [3.96, 0.26], yaw_deg: 180}
objects:
  - {id: statue_1, category: Statue, on: shelf_2, surface: shelf_3, at: [0.15, 0.0]}
  - {id: tissuebox_1, category: TissueBox, on: tvstand_1, surface: top, at: [-0.05, -0.1]}
  - {id: box_1, category: Box, on: sidetable_2, surface: top, at: [0.0, 0.0]}
  - {id: newspaper_1, category: Newspaper, in: cabinet_1, surface: shelf, at: [-0.05, -0.1]}
  - {id: laptop_1, category: Laptop, on: sidetable_1, surface: top, at: [0.0, 0.05]}
  - {id: cd_1, category: CD, on: sofa_1, at: [-0.2, -0.05]}
  - {id: remotecontrol_1, category: RemoteControl, on: armchair_1, at: [-0.05, 0.0]}
  - {id: book_1, category: Book, on: shelf_1, surface: shelf_1, at: [-0.2, 0.0]}
  - {id: keychain_1, category: KeyChain, on: coffeetable_1, surface: top, at: [0.25, 0.0]}
  - {id: cellphone_1, category: CellPhone, on: dresser_1, at: [-0.45, 0.1]}
  - {id: pillow_1, category: Pillow, on: sofa_1, at: [-0.4, 0.0]}
  - {id: creditcard_1, category: CreditCard, on: armchair_1, at: [0.0, -0.05]}
  - {id: cellphone_2, category: CellPhone, in: box_1, at: [0.0, 0.05]}
lights:
  - {pos: [1.125, 2.625, 2.3]}
  - {pos: [3.375, 2.625, 2.3]}
  - {pos: [5.625, 2.625, 2.3]}
ego_spawn: [4.25, 1.5, 180]
human_spawn: [3.75, 3.25, 180]
