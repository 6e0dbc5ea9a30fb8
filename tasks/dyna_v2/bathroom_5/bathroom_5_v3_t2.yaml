include: [_common.yaml]
id: bathroom_5_v3_t2
ego: {position: [3.5, 3.0], heading_deg: 270}
human: {position: [2.0, 1.5], heading_deg: 180}
instructions:
  clear: "First pick up the cloth and place it in the drawer. Next, pick up the candle from the toilet and place it in the bathtub."
  medium: "I need the cloth in the drawer and the candle from the toilet in the bathtub, please."
  vague: "Things are all over the place in the bathroom. The cleaning rag should be in the drawer, and I'd like the thing I light in the evening from the toilet in the bathtub too."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Drawer]
  - [Pick, Candle]
  - [Put, Candle, Bathtub]
targets: {Cloth: cloth_1, Drawer: drawer_1, Candle: candle_1, Bathtub: bathtub_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: cloth_1, in: drawer_1}
  - {object: candle_1, in: bathtub_1}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [PutObject, drawer_1]]
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
expert_steps: 38
notes: "Two placements (Pick Cloth; Put Cloth Drawer; Pick Candle; Put Candle Bathtub); after sub-goal 2 the human shifts candle_1 a short way, from toilet_1 to countertop_1."
