name: bathroom_3
category: bathroom
description: >-
  Small bathroom, 3 x 2.75 m. A bathtub on the north wall next to a shelf; a toilet and a laundry hamper on the
  east wall; a sink, a counter top, a drawer unit and a garbage can along the south wall; a towel holder on the
  west wall.
rooms:
  - {name: bathroom, type: bathroom, min: [0, 0], max: [3, 2.75]}
furniture:
  - {id: bathtub_1, category: Bathtub, pos: [0.85, 2.325], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [2.1, 2.525], yaw_deg: 0}
  - {id: toilet_1, category: Toilet, pos: [2.6, 1.9], yaw_deg: 270}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [2.75, 1.0], yaw_deg: 270}
  - {id: sink_1, category: Sink, pos: [0.5, 0.39], yaw_deg: 180}
  - {id: countertop_1, category: CounterTop, pos: [1.3, 0.39], yaw_deg: 180, size_m: [0.7, 0.6, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [1.9, 0.275], yaw_deg: 180}
  - {id: garbagecan_1, category: GarbageCan, pos: [2.75, 0.25]}
  - {id: towelholder_1, category: TowelHolder, pos: [0.11, 1.3], yaw_deg: 90}
  - {id: mirror_1, category: Mirror, pos: [0.5, 0.065], yaw_deg: 180}
objects:
  - {id: toiletpaper_1, category: ToiletPaper, on: toilet_1}
  - {id: spraybottle_1, category: SprayBottle, on: shelf_1, at: [-0.3, 0.0], surface: shelf_1}
  - {id: toiletpaper_2, category: ToiletPaper, on: shelf_1, at: [0.0, 0.0], surface: shelf_2}
  - {id: tissuebox_1, category: TissueBox, on: shelf_1, at: [0.28, 0.0], surface: shelf_2}
  - {id: soapbar_1, category: SoapBar, in: sink_1}
  - {id: soapbottle_1, category: SoapBottle, on: countertop_1, at: [-0.15, 0.0]}
  - {id: candle_1, category: Candle, on: countertop_1, at: [0.15, 0.0]}
  - {id: cloth_1, category: Cloth, in: drawer_1}
  - {id: soapbar_2, category: SoapBar, in: drawer_1}
  - {id: towel_1, category: Towel, on: towelholder_1}
  - {id: handtowel_1, category: HandTowel, in: laundryhamper_1}
  - {id: soapbottle_2, category: SoapBottle, in: bathtub_1}
  - {id: cloth_2, category: Cloth, in: bathtub_1}
lights:
  - {pos: [1.0, 1.4, 2.3]}
  - {pos: [2.1, 1.4, 2.3]}
ego_spawn: [1.0, 1.25, 0]
human_spawn: [2.0, 1.5, 180]
