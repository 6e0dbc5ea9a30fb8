name: bathroom_2
category: bathroom
description: >-
  Large bathroom, 4 x 3.5 m. A bathtub on the west wall with a laundry hamper and a garbage can beside it; a
  toilet, a towel holder and a shelf on the north wall; a vanity run (sink and counter top) on the east wall; a
  base cabinet and a drawer unit on the south wall.
rooms:
  - {name: bathroom, type: bathroom, min: [0, 0], max: [4, 3.5]}
furniture:
  - {id: bathtub_1, category: Bathtub, pos: [0.425, 2.65], yaw_deg: 90}
  - {id: toilet_1, category: Toilet, pos: [1.5, 3.1], yaw_deg: 0}
  - {id: towelholder_1, category: TowelHolder, pos: [2.3, 3.39], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [3.3, 3.275], yaw_deg: 0}
  - {id: sink_1, category: Sink, pos: [3.61, 0.5], yaw_deg: 270, size_m: [0.9, 0.6, 0.92]}
  - {id: countertop_1, category: CounterTop, pos: [3.61, 1.65], yaw_deg: 270, size_m: [1.4, 0.6, 0.92]}
  - {id: cabinet_1, category: Cabinet, pos: [1.5, 0.3], yaw_deg: 180}
  - {id: drawer_1, category: Drawer, pos: [2.35, 0.275], yaw_deg: 180}
  - {id: garbagecan_1, category: GarbageCan, pos: [0.3, 0.3]}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [0.25, 1.2], yaw_deg: 90}
  - {id: mirror_1, category: Mirror, pos: [3.935, 0.5], yaw_deg: 270}
objects:
  - {id: toiletpaper_1, category: ToiletPaper, on: toilet_1}
  - {id: towel_1, category: Towel, on: towelholder_1}
  - {id: cloth_2, category: Cloth, on: shelf_1, at: [-0.25, 0.0], surface: shelf_1}
  - {id: toiletpaper_3, category: ToiletPaper, on: shelf_1, at: [0.25, 0.0], surface: shelf_2}
  - {id: soapbar_1, category: SoapBar, in: sink_1}
  - {id: soapbottle_1, category: SoapBottle, on: countertop_1, at: [0.45, 0.0]}
  - {id: spraybottle_1, category: SprayBottle, on: countertop_1, at: [0.0, 0.0]}
  - {id: tissuebox_1, category: TissueBox, on: countertop_1, at: [-0.4, 0.0]}
  - {id: candle_1, category: Candle, in: bathtub_1, at: [0.0, 0.5]}
  - {id: soapbottle_2, category: SoapBottle, in: bathtub_1, at: [0.0, -0.5]}
  - {id: toiletpaper_2, category: ToiletPaper, in: cabinet_1}
  - {id: spraybottle_2, category: SprayBottle, in: cabinet_1}
  - {id: cloth_1, category: Cloth, in: drawer_1}
  - {id: soapbar_2, category: SoapBar, in: drawer_1}
  - {id: handtowel_1, category: HandTowel, in: laundryhamper_1}
lights:
  - {pos: [1.25, 1.75, 2.3]}
  - {pos: [2.75, 1.75, 2.3]}
ego_spawn: [2.0, 1.5, 90]
human_spawn: [1.25, 2.25, 0]
