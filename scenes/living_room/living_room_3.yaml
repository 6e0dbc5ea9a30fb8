name: living_room_3
category: living_room
description: >-
  Square living room, 5 x 5 m. A sofa on the south wall faces north across a coffee table to a TV stand on the
  north wall; an armchair on the east wall, a dresser in the north-east, a shelf on the west wall, side tables
  in two corners and an ottoman in the south-east corner.
rooms:
  - {name: living_room, type: living_room, min: [0, 0], max: [5, 5]}
furniture:
  - {id: tvstand_1, category: TVStand, pos: [2.0, 4.725], yaw_deg: 0}
  - {id: television_1, category: Television, pos: [2.0, 4.8], yaw_deg: 0, on: tvstand_1}
  - {id: sofa_1, category: Sofa, pos: [2.25, 0.5], yaw_deg: 180}
  - {id: coffeetable_1, category: CoffeeTable, pos: [2.25, 2.0]}
  - {id: armchair_1, category: ArmChair, pos: [4.525, 2.25], yaw_deg: 270}
  - {id: dresser_1, category: Dresser, pos: [4.2, 4.7], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [0.225, 2.5], yaw_deg: 90}
  - {id: sidetable_1, category: SideTable, pos: [0.75, 0.3]}
  - {id: sidetable_2, category: SideTable, pos: [0.4, 4.5]}
  - {id: ottoman_1, category: Ottoman, pos: [4.4, 0.5]}
  - {id: floorlamp_1, category: FloorLamp, pos: [4.6, 3.4]}
  - {id: houseplant_1, category: HousePlant, pos: [0.3, 1.2]}
  - {id: painting_1, category: Painting, pos: [0.07, 3.6], yaw_deg: 90}
objects:
  - {id: pillow_1, category: Pillow, on: sofa_1, at: [0.5, 0.0]}
  - {id: remotecontrol_1, category: RemoteControl, on: sofa_1, at: [-0.4, 0.0]}
  - {id: newspaper_1, category: Newspaper, on: coffeetable_1, at: [-0.3, 0.0]}
  - {id: box_1, category: Box, on: coffeetable_1, at: [0.3, 0.0]}
  - {id: keychain_1, category: KeyChain, in: box_1, at: [-0.1, 0.0]}
  - {id: cd_1, category: CD, in: box_1, at: [0.08, 0.0]}
  - {id: pillow_2, category: Pillow, on: armchair_1}
  - {id: laptop_1, category: Laptop, on: ottoman_1}
  - {id: book_1, category: Book, on: shelf_1, at: [-0.2, 0.0], surface: shelf_2}
  - {id: vase_1, category: Vase, on: shelf_1, at: [0.25, 0.0], surface: shelf_1}
  - {id: statue_1, category: Statue, on: dresser_1, at: [-0.35, 0.0]}
  - {id: watch_1, category: Watch, on: dresser_1, at: [0.3, 0.0]}
  - {id: creditcard_1, category: CreditCard, on: sidetable_1, at: [0.1, 0.0]}
  - {id: tissuebox_1, category: TissueBox, on: sidetable_1, at: [-0.08, 0.1]}
  - {id: candle_1, category: Candle, on: sidetable_2}
  - {id: remotecontrol_2, category: RemoteControl, on: tvstand_1, at: [0.5, -0.12]}
lights:
  - {pos: [1.75, 2.5, 2.3]}
  - {pos: [3.75, 2.5, 2.3]}
ego_spawn: [1.0, 3.5, 0]
human_spawn: [3.75, 1.25, 90]
