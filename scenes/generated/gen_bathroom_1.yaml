name: gen_bathroom_1
category: bathroom
description: "Generated bathroom, 3.75 x 2.75 m (hitmem scenes generate bathroom --seed 1). east wall: toilet, towel holder; north wall: laundry hamper, garbage can; south wall: sink, counter top, drawer; west wall: bathtub, shelf."
rooms:
  - {name: bathroom, type: bathroom, min: [0.0, 0.0], max: [3.75, 2.75]}
furniture:
  - {id: bathtub_1, category: Bathtub, pos: [0.435, 1.81], yaw_deg: 90, size_m: [1.7, 0.75, 0.58]}
  - {id: toilet_1, category: Toilet, pos: [3.34, 2.46], yaw_deg: 270}
  - {id: sink_1, category: Sink, pos: [2.96, 0.36], yaw_deg: 180, size_m: [0.9, 0.6, 0.92]}
  - {id: countertop_1, category: CounterTop, pos: [2.01, 0.36], yaw_deg: 180, size_m: [1.0, 0.6, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [1.26, 0.285], yaw_deg: 180}
  - {id: shelf_1, category: Shelf, pos: [0.235, 0.56], yaw_deg: 90, size_m: [0.8, 0.35, 1.6]}
  - {id: towelholder_1, category: TowelHolder, pos: [3.63, 1.96], yaw_deg: 270}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [1.735, 2.49], yaw_deg: 0}
  - {id: garbagecan_1, category: GarbageCan, pos: [2.12, 2.53], yaw_deg: 0}
objects:
  - {id: towel_1, category: Towel, on: towelholder_1}
  - {id: toiletpaper_1, category: ToiletPaper, in: bathtub_1, at: [-0.35, 0.0]}
  - {id: soapbar_1, category: SoapBar, in: sink_1, at: [-0.15, 0.0]}
  - {id: candle_1, category: Candle, on: shelf_1, surface: shelf_0, at: [-0.1, -0.05]}
  - {id: soapbottle_1, category: SoapBottle, on: toilet_1, surface: lid}
  - {id: handtowel_1, category: HandTowel, in: laundryhamper_1, at: [0.0, -0.1]}
  - {id: spraybottle_1, category: SprayBottle, on: countertop_1, at: [0.35, -0.05]}
  - {id: tissuebox_1, category: TissueBox, on: toilet_1, surface: tank}
  - {id: cloth_1, category: Cloth, in: drawer_1, surface: drawer_0, at: [-0.05, 0.0]}
  - {id: tissuebox_2, category: TissueBox, on: shelf_1, surface: shelf_3, at: [0.15, 0.0]}
  - {id: handtowel_2, category: HandTowel, in: bathtub_1, at: [0.35, 0.15]}
  - {id: soapbar_2, category: SoapBar, in: sink_1, at: [0.1, 0.0]}
  - {id: candle_2, category: Candle, on: countertop_1, at: [0.05, 0.15]}
  - {id: spraybottle_2, category: SprayBottle, on: countertop_1, at: [-0.25, 0.1]}
  - {id: toiletpaper_2, category: ToiletPaper, in: drawer_1, surface: drawer_1, at: [-0.1, -0.05]}
lights:
  - {pos: [1.875, 1.375, 2.3]}
ego_spawn: [2.5, 2.0, 180]
human_spawn: [1.75, 1.25, 0]
