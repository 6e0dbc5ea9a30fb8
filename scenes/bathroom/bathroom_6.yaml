name: bathroom_6
category: bathroom
description: "Dyna v2 bathroom (the v1 bathrooms are too small for its 3-5 sub-goal tasks), generated, 4.75 x 3.75 m (hitmem scenes generate bathroom --seed 16 --size 4.75,3.75). east wall: laundry hamper; north wall: toilet, sink, counter top, garbage can; south wall: bathtub, drawer, towel holder; west wall: shelf."
rooms:
  - {name: bathroom, type: bathroom, min: [0.0, 0.0], max: [4.75, 3.75]}
furniture:
  - {id: bathtub_1, category: Bathtub, pos: [0.91, 0.435], yaw_deg: 180, size_m: [1.5, 0.75, 0.58]}
  - {id: toilet_1, category: Toilet, pos: [0.51, 3.34], yaw_deg: 0}
  - {id: sink_1, category: Sink, pos: [1.16, 3.39], yaw_deg: 0, size_m: [0.9, 0.6, 0.92]}
  - {id: countertop_1, category: CounterTop, pos: [2.11, 3.39], yaw_deg: 0, size_m: [1.0, 0.6, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [1.91, 0.285], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [0.235, 1.96], yaw_deg: 90, size_m: [0.8, 0.35, 1.6]}
  - {id: towelholder_1, category: TowelHolder, pos: [4.63, 0.36], yaw_deg: 270}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [4.49, 0.885], yaw_deg: 270}
  - {id: garbagecan_1, category: GarbageCan, pos: [2.77, 3.53], yaw_deg: 0}
objects:
  - {id: towel_1, category: Towel, in: bathtub_1, at: [0.25, 0.0]}
  - {id: toiletpaper_1, category: ToiletPaper, on: shelf_1, surface: shelf_2, at: [0.0, 0.05]}
  - {id: candle_1, category: Candle, on: toilet_1, surface: tank}
  - {id: soapbottle_1, category: SoapBottle, on: countertop_1, at: [0.0, -0.2]}
  - {id: soapbar_1, category: SoapBar, in: sink_1, at: [0.2, -0.05]}
  - {id: cloth_1, category: Cloth, in: drawer_1, surface: drawer_1, at: [0.05, 0.05]}
  - {id: tissuebox_1, category: TissueBox, on: countertop_1, at: [0.2, 0.0]}
  - {id: spraybottle_1, category: SprayBottle, in: bathtub_1, at: [-0.05, -0.1]}
  - {id: handtowel_1, category: HandTowel, in: laundryhamper_1, at: [0.0, 0.1]}
  - {id: towel_2, category: Towel, on: towelholder_1}
  - {id: soapbottle_2, category: SoapBottle, in: drawer_1, surface: drawer_1, at: [0.05, -0.1]}
  - {id: tissuebox_2, category: TissueBox, on: toilet_1, surface: lid}
  - {id: candle_2, category: Candle, on: shelf_1, surface: shelf_2, at: [-0.2, -0.05]}
  - {id: toiletpaper_2, category: ToiletPaper, on: countertop_1, at: [-0.35, 0.2]}
  - {id: handtowel_2, category: HandTowel, in: laundryhamper_1, at: [0.0, -0.05]}
lights:
  - {pos: [1.188, 1.875, 2.3]}
  - {pos: [3.562, 1.875, 2.3]}
ego_spawn: [3.25, 1.5, 180]
human_spawn: [2.25, 1.0, 90]
