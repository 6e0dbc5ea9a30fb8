name: bathroom_5
category: bathroom
description: "Dyna v2 bathroom (the v1 bathrooms are too small for its 3-5 sub-goal tasks), generated, 4.75 x 3.75 m (hitmem scenes generate bathroom --seed 13 --size 4.75,3.75). east wall: toilet, counter top, shelf, garbage can; north wall: laundry hamper; south wall: sink; west wall: bathtub, drawer, towel holder."
rooms:
  - {name: bathroom, type: bathroom, min: [0.0, 0.0], max: [4.75, 3.75]}
furniture:
  - {id: bathtub_1, category: Bathtub, pos: [0.435, 1.01], yaw_deg: 90, size_m: [1.7, 0.75, 0.58]}
  - {id: toilet_1, category: Toilet, pos: [4.34, 2.96], yaw_deg: 270}
  - {id: sink_1, category: Sink, pos: [1.96, 0.36], yaw_deg: 180, size_m: [0.9, 0.6, 0.92]}
  - {id: countertop_1, category: CounterTop, pos: [4.39, 2.36], yaw_deg: 270, size_m: [0.8, 0.6, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [0.285, 2.11], yaw_deg: 90}
  - {id: shelf_1, category: Shelf, pos: [4.515, 1.56], yaw_deg: 270, size_m: [0.8, 0.35, 1.6]}
  - {id: towelholder_1, category: TowelHolder, pos: [0.12, 2.66], yaw_deg: 90}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [0.535, 3.49], yaw_deg: 0}
  - {id: garbagecan_1, category: GarbageCan, pos: [4.53, 0.97], yaw_deg: 270}
objects:
  - {id: tissuebox_1, category: TissueBox, on: shelf_1, surface: shelf_3, at: [0.05, 0.0]}
  - {id: handtowel_1, category: HandTowel, in: laundryhamper_1, at: [0.0, 0.05]}
  - {id: toiletpaper_1, category: ToiletPaper, in: bathtub_1, at: [0.1, 0.0]}
  - {id: cloth_1, category: Cloth, in: sink_1, at: [0.0, 0.0]}
  - {id: soapbottle_1, category: SoapBottle, on: toilet_1, surface: lid}
  - {id: soapbar_1, category: SoapBar, in: drawer_1, surface: drawer_0, at: [-0.1, -0.1]}
  - {id: spraybottle_1, category: SprayBottle, on: countertop_1, at: [-0.15, 0.0]}
  - {id: towel_1, category: Towel, on: towelholder_1}
  - {id: candle_1, category: Candle, on: toilet_1, surface: lid}
  - {id: candle_2, category: Candle, on: shelf_1, surface: shelf_0, at: [-0.05, -0.1]}
  - {id: spraybottle_2, category: SprayBottle, on: countertop_1, at: [-0.25, -0.25]}
  - {id: soapbar_2, category: SoapBar, in: sink_1, at: [0.05, -0.05]}
lights:
  - {pos: [1.188, 1.875, 2.3]}
  - {pos: [3.562, 1.875, 2.3]}
ego_spawn: [3.5, 2.75, 180]
human_spawn: [2.25, 2.0, 0]
