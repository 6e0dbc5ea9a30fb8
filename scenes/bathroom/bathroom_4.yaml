name: bathroom_4
category: bathroom
description: "Dyna v2 bathroom (the v1 bathrooms are too small for its 3-5 sub-goal tasks), generated, 4.75 x 3.75 m (hitmem scenes generate bathroom --seed 12 --size 4.75,3.75). east wall: sink, shelf, laundry hamper, garbage can; north wall: drawer, towel holder, cabinet; south wall: toilet; west wall: bathtub, counter top."
rooms:
  - {name: bathroom, type: bathroom, min: [0.0, 0.0], max: [4.75, 3.75]}
furniture:
  - {id: bathtub_1, category: Bathtub, pos: [0.435, 0.81], yaw_deg: 90, size_m: [1.5, 0.75, 0.58]}
  - {id: toilet_1, category: Toilet, pos: [1.71, 0.41], yaw_deg: 180}
  - {id: sink_1, category: Sink, pos: [4.39, 3.21], yaw_deg: 270, size_m: [0.9, 0.6, 0.92]}
  - {id: countertop_1, category: CounterTop, pos: [0.36, 2.06], yaw_deg: 90, size_m: [1.0, 0.6, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [3.11, 3.465], yaw_deg: 0}
  - {id: shelf_1, category: Shelf, pos: [4.515, 2.36], yaw_deg: 270, size_m: [0.8, 0.35, 1.6]}
  - {id: towelholder_1, category: TowelHolder, pos: [2.56, 3.63], yaw_deg: 0}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [4.49, 1.735], yaw_deg: 270}
  - {id: garbagecan_1, category: GarbageCan, pos: [4.53, 1.32], yaw_deg: 270}
  - {id: cabinet_1, category: Cabinet, pos: [1.96, 3.465], yaw_deg: 0, size_m: [0.6, 0.45, 0.8]}
objects:
  - {id: towel_1, category: Towel, on: towelholder_1}
  - {id: spraybottle_1, category: SprayBottle, in: bathtub_1, at: [0.3, 0.15]}
  - {id: tissuebox_1, category: TissueBox, on: toilet_1, surface: lid}
  - {id: candle_1, category: Candle, on: countertop_1, at: [0.35, 0.2]}
  - {id: toiletpaper_1, category: ToiletPaper, on: shelf_1, surface: shelf_3, at: [-0.25, 0.05]}
  - {id: cloth_1, category: Cloth, in: cabinet_1, surface: inside, at: [0.05, 0.0]}
  - {id: soapbar_1, category: SoapBar, in: sink_1, at: [-0.05, -0.05]}
  - {id: soapbottle_1, category: SoapBottle, in: drawer_1, surface: drawer_1, at: [0.1, 0.1]}
  - {id: handtowel_1, category: HandTowel, in: laundryhamper_1, at: [0.0, -0.05]}
  - {id: candle_2, category: Candle, on: shelf_1, surface: shelf_0, at: [0.15, 0.0]}
  - {id: soapbar_2, category: SoapBar, in: bathtub_1, at: [-0.05, -0.05]}
  - {id: spraybottle_2, category: SprayBottle, on: countertop_1, at: [-0.25, 0.0]}
  - {id: handtowel_2, category: HandTowel, in: laundryhamper_1, at: [0.0, 0.1]}
  - {id: cloth_2, category: Cloth, in: cabinet_1, surface: shelf, at: [-0.05, 0.0]}
  - {id: toiletpaper_2, category: ToiletPaper, in: drawer_1, surface: drawer_0, at: [-0.05, 0.0]}
lights:
  - {pos: [1.188, 1.875, 2.3]}
  - {pos: [3.562, 1.875, 2.3]}
ego_spawn: [3.75, 1.5, 90]
human_spawn: [1.25, 2.75, 0]
