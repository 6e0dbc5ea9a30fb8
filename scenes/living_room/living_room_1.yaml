name: living_room_1
category: living_room
description: >-
  Living room, 6 x 4.5 m. A sofa against the north wall, flanked by two side tables, faces a TV stand with a
  television on the south wall across a coffee table. An armchair on the east side, a dresser on the west wall,
  a low shelf in the south-west corner and an ottoman by the TV.
rooms:
  - {name: living_room, type: living_room, min: [0, 0], max: [6, 4.5]}
furniture:
  - {id: tvstand_1, category: TVStand, pos: [3.0, 0.275], yaw_deg: 180}
  - {id: television_1, category: Television, pos: [3.0, 0.2], yaw_deg: 180, on: tvstand_1}
  - {id: sofa_1, category: Sofa, pos: [3.0, 4.0], yaw_deg: 0}
  - {id: sidetable_1, category: SideTable, pos: [1.65, 4.15]}
  - {id: sidetable_2, category: SideTable, pos: [4.35, 4.15]}
  - {id: coffeetable_1, category: CoffeeTable, pos: [3.0, 2.25]}
  - {id: armchair_1, category: ArmChair, pos: [5.525, 2.5], yaw_deg: 270}
  - {id: ottoman_1, category: Ottoman, pos: [4.75, 0.9]}
  - {id: dresser_1, category: Dresser, pos: [0.3, 2.25], yaw_deg: 90}
  - {id: shelf_1, category: Shelf, pos: [0.75, 0.225], yaw_deg: 180}
  - {id: floorlamp_1, category: FloorLamp, pos: [5.6, 4.1]}
  - {id: houseplant_1, category: HousePlant, pos: [0.3, 4.2]}
  - {id: painting_1, category: Painting, pos: [0.07, 3.3], yaw_deg: 90}
objects:
  - {id: pillow_1, category: Pillow, on: sofa_1, at: [-0.6, 0.0]}
  - {id: remotecontrol_1, category: RemoteControl, on: sofa_1, at: [0.4, 0.0]}
  - {id: pillow_2, category: Pillow, on: armchair_1}
  - {id: laptop_1, category: Laptop, on: coffeetable_1, at: [-0.3, 0.0]}
  - {id: newspaper_1, category: Newspaper, on: coffeetable_1, at: [0.3, 0.0]}
  - {id: candle_1, category: Candle, on: coffeetable_1, at: [0.0, 0.2]}
  - {id: box_1, category: Box, on: sidetable_1}
  - {id: keychain_1, category: KeyChain, in: box_1}
  - {id: creditcard_1, category: CreditCard, in: box_1}
  - {id: watch_1, category: Watch, on: sidetable_2, at: [0.1, 0.0]}
  - {id: tissuebox_1, category: TissueBox, on: sidetable_2, at: [-0.08, 0.1]}
  - {id: vase_1, category: Vase, on: dresser_1}
  - {id: statue_1, category: Statue, on: shelf_1, at: [-0.25, 0.0], surface: shelf_2}
  - {id: book_1, category: Book, on: shelf_1, at: [0.2, 0.0], surface: shelf_1}
  - {id: remotecontrol_2, category: RemoteControl, on: tvstand_1, at: [0.5, -0.12]}
  - {id: cellphone_1, category: CellPhone, on: ottoman_1}
lights:
  - {pos: [1.5, 2.25, 2.3]}
  - {pos: [4.5, 2.25, 2.3]}
ego_spawn: [1.5, 1.25, 0]
human_spawn: [4.5, 2.5, 180]
