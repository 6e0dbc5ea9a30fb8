name: living_room_2
category: living_room
description: >-
  Large living room, 7 x 6 m. A free-standing sofa faces east across a coffee table to a TV stand on the east
  wall, with side tables at both ends and two armchairs facing each other across the coffee table. Behind the
  sofa, a dresser on the west wall; shelves on the north wall; an ottoman in the south-west corner.
rooms:
  - {name: living_room, type: living_room, min: [0, 0], max: [7, 6]}
furniture:
  - {id: sofa_1, category: Sofa, pos: [2.75, 3.0], yaw_deg: 90}
  - {id: sidetable_1, category: SideTable, pos: [2.75, 1.65]}
  - {id: sidetable_2, category: SideTable, pos: [2.75, 4.35]}
  - {id: coffeetable_1, category: CoffeeTable, pos: [4.25, 3.0], yaw_deg: 90}
  - {id: tvstand_1, category: TVStand, pos: [6.725, 3.0], yaw_deg: 270}
  - {id: television_1, category: Television, pos: [6.85, 3.0], yaw_deg: 270, on: tvstand_1}
  - {id: armchair_1, category: ArmChair, pos: [4.25, 1.2], yaw_deg: 180}
  - {id: armchair_2, category: ArmChair, pos: [4.25, 4.8], yaw_deg: 0}
  - {id: dresser_1, category: Dresser, pos: [0.3, 3.0], yaw_deg: 90}
  - {id: shelf_1, category: Shelf, pos: [1.0, 5.775], yaw_deg: 0}
  - {id: shelf_2, category: Shelf, pos: [6.0, 5.775], yaw_deg: 0}
  - {id: ottoman_1, category: Ottoman, pos: [1.0, 1.0]}
  - {id: floorlamp_1, category: FloorLamp, pos: [6.65, 5.0]}
  - {id: houseplant_1, category: HousePlant, pos: [6.6, 0.5]}
  - {id: painting_1, category: Painting, pos: [3.0, 0.07], yaw_deg: 180}
objects:
  - {id: pillow_1, category: Pillow, on: sofa_1, at: [-0.55, 0.0]}
  - {id: pillow_2, category: Pillow, on: sofa_1, at: [0.55, 0.0]}
  - {id: remotecontrol_1, category: RemoteControl, on: coffeetable_1, at: [-0.3, 0.0]}
  - {id: newspaper_1, category: Newspaper, on: coffeetable_1, at: [0.25, 0.0]}
  - {id: vase_1, category: Vase, on: sidetable_1}
  - {id: keychain_1, category: KeyChain, on: sidetable_2}
  - {id: laptop_1, category: Laptop, on: armchair_2}
  - {id: box_1, category: Box, on: ottoman_1}
  - {id: creditcard_1, category: CreditCard, in: box_1}
  - {id: watch_1, category: Watch, in: box_1}
  - {id: book_1, category: Book, on: shelf_1, at: [-0.2, 0.0], surface: shelf_2}
  - {id: book_2, category: Book, on: shelf_1, at: [0.2, 0.0], surface: shelf_2}
  - {id: statue_1, category: Statue, on: shelf_2, surface: shelf_1}
  - {id: candle_1, category: Candle, on: dresser_1, at: [-0.3, 0.0]}
  - {id: tissuebox_1, category: TissueBox, on: dresser_1, at: [0.3, 0.0]}
  - {id: cellphone_1, category: CellPhone, on: tvstand_1, at: [0.5, -0.12]}
lights:
  - {pos: [1.75, 3.0, 2.3]}
  - {pos: [4.25, 3.0, 2.3]}
  - {pos: [6.0, 3.0, 2.3]}
ego_spawn: [5.5, 3.0, 180]
human_spawn: [1.5, 4.5, 270]
