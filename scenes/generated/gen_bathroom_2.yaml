name: gen_bathroom_2
category: bathroom
description: "Generated bathroom, 3.75 x 3 m (hitmem scenes generate bathroom --seed 2). east wall: bathtub, toilet, counter top; north wall: shelf, towel holder; west wall: sink, drawer, laundry hamper, garbage can."
rooms:
  - {name: bathroom, type: bathroom, min: [0.0, 0.0], max: [3.75, 3.0]}
furniture:
  - {id: bathtub_1, category: Bathtub, pos: [3.315, 2.11], yaw_deg: 270, size_m: [1.6, 0.75, 0.58]}
  - {id: toilet_1, category: Toilet, pos: [3.34, 1.11], yaw_deg: 270}
  - {id: sink_1, category: Sink, pos: [0.36, 2.21], yaw_deg: 90, size_m: [0.9, 0.6, 0.92]}
  - {id: countertop_1, category: CounterTop, pos: [3.39, 0.51], yaw_deg: 270, size_m: [0.8, 0.6, 0.92]}
  - {id: drawer_1, category: Drawer, pos: [0.285, 1.51], yaw_deg: 90}
  - {id: shelf_1, category: Shelf, pos: [1.81, 2.765], yaw_deg: 0, size_m: [0.8, 0.35, 1.6]}
  - {id: towelholder_1, category: TowelHolder, pos: [1.11, 2.88], yaw_deg: 0}
  - {id: laundryhamper_1, category: LaundryHamper, pos: [0.26, 1.035], yaw_deg: 90}
  - {id: garbagecan_1, category: GarbageCan, pos: [0.22, 0.62], yaw_deg: 90}
objects:
  - {id: cloth_1, category: Cloth, in: laundryhamper_1, at: [0.0, 0.0]}
  - {id: spraybottle_1, category: SprayBottle, on: countertop_1, at: [0.0, 0.05]}
  - {id: soapbottle_1, category: SoapBottle, in: drawer_1, surface: drawer_0, at: [0.1, 0.05]}
  - {id: tissuebox_1, category: TissueBox, on: shelf_1, surface: shelf_0, at: [0.05, 0.05]}
  - {id: candle_1, category: Candle, on: toilet_1, surface: lid}
  - {id: soapbar_1, category: SoapBar, in: sink_1, at: [-0.15, 0.0]}
  - {id: toiletpaper_1, category: ToiletPaper, in: bathtub_1, at: [-0.15, 0.1]}
  - {id: towel_1, category: Towel, on: towelholder_1}
  - {id: handtowel_1, category: HandTowel, in: bathtub_1, at: [-0.05, 0.0]}
  - {id: toiletpaper_2, category: ToiletPaper, on: countertop_1, at: [-0.1, 0.2]}
  - {id: soapbar_2, category: SoapBar, on: toilet_1, surface: tank}
  - {id: towel_2, category: Towel, in: bathtub_1, at: [-0.2, -0.05]}
  - {id: spraybottle_2, category: SprayBottle, on: shelf_1, surface: shelf_3, at: [-0.15, 0.0]}
  - {id: tissuebox_2, category: TissueBox, on: shelf_1, surface: shelf_2, at: [0.15, 0.0]}
  - {id: handtowel_2, category: HandTowel, in: bathtub_1, at: [0.3, 0.15]}
lights:
  - {pos: [1.875, 1.5, 2.3]}
ego_spawn: [2.0, 1.75, 180]
human_spawn: [1.25, 1.0, 0]
