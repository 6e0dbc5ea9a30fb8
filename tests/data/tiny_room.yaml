name: tiny_room
category: kitchen
description: Two-object test room used by the unit tests.
rooms:
  - {name: kitchen, type: kitchen, min: [0, 0], max: [4, 3]}
furniture:
  - {id: table_1, category: DiningTable, pos: [2.0, 1.5]}
  - {id: cabinet_1, category: Cabinet, pos: [0.75, 2.7], yaw_deg: 0}
  - {id: tv_1, category: Television, pos: [3.3, 2.85]}
objects:
  - {id: bowl_1, category: Bowl, on: table_1}
  - {id: apple_1, category: Apple, in: bowl_1}
  - {id: cup_1, category: Cup, in: cabinet_1}
ego_spawn: [0.5, 0.5, 0]
human_spawn: [3.5, 0.5, 180]
