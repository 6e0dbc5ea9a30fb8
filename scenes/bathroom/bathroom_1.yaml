name: bathroom_1
category: bathroom
description: >-
  Bathroom, 3.5 x 3 m. A bathtub along the north wall next to a shelf; a toilet and a drawer unit on the east
  wall; a vanity sink with a mirror above it and a counter top along the south wall, a garbage can in the
  south-east corner; a laundry hamper and a towel holder on the west wall.
rooms:
  - {name: bathroom, type: bathroom, min: [0, 0], max: [3.5, 3]}
furniture:
  - {id: bathtub_1, category: Bathtub, pos: [0.85, 2.575], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [2.35, 2.775], yaw_deg: 0}
  - {id: toilet_1, category: Toilet, pos: [3.1, 2.0], yaw_deg: 270}
  - {id: drawer_1, category: Drawer, pos: [3.225, 1.15], yaw_deg: 270}
  - {id: sink_1, category: Sink, pos: [1.0, 0.39], yaw_deg: 180}
  - {id: countertop_1, category: CounterTop, pos: [1.95, 0.39], yaw_deg: 180, size_m: [1.0, 0.6, 0.92]}
  - {id: garbagecan_1, category: GarbageCan, pos: [3.25, 0.25]}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [0.25, 0.92], yaw_deg: 90}
  - {id: towelholder_1, category: TowelHolder, pos: [0.11, 1.55], yaw_deg: 90}
  - {id: mirror_1, category: Mirror, pos: [1.0, 0.065], yaw_deg: 180}
objects:
  - {id: toiletpaper_1, category: ToiletPaper, on: toilet_1}
  - {id: tissuebox_1, category: TissueBox, on: shelf_1, at: [0.25, 0.0], surface: shelf_2}
  - {id: toiletpaper_2, category: ToiletPaper, on: shelf_1, at: [-0.3, 0.0], surface: shelf_1}
  - {id: spraybottle_1, category: SprayBottle, on: shelf_1, at: [0.0, 0.0], surface: shelf_2}
  - {id: toiletpaper_3, category: ToiletPaper, in: drawer_1}
  - {id: cloth_1, category: Cloth, in: drawer_1}
  - {id: soapbar_1, category: SoapBar, in: sink_1}
  - {id: soapbottle_1, category: SoapBottle, on: countertop_1, at: [-0.25, 0.0]}
  - {id: candle_1, category: Candle, on: countertop_1, at: [0.25, 0.0]}
  - {id: towel_1, category: Towel, on: towelholder_1}
  - {id: handtowel_1, category: HandTowel, in: laundryhamper_1}
  - {id: cloth_2, category: Cloth, in: bathtub_1, at: [0.4, 0.0]}
  - {id: soapbar_2, category: SoapBar, in: bathtub_1}
lights:
  - {pos: [1.25, 1.5, 2.3]}
  - {pos: [2.5, 1.5, 2.3]}
ego_spawn: [1.0, 1.25, 0]
human_spawn: [2.25, 1.75, 180]
