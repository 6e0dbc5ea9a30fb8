include: [_common.yaml]
id: bathroom_6_v3_t4
ego: {position: [3.0, 1.25], heading_deg: 270}
human: {position: [2.0, 1.25], heading_deg: 180}
instructions:
  clear: "First pick up the cloth and place it in the sink. Next, pick up the spray bottle and place it on the toilet."
  medium: "Could you put the cloth in the sink and the spray bottle on the toilet?"
  vague: "Before I sit down, I'd like the cleaning rag in the sink and the cleaning spray on the toilet."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Sink]
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Toilet]
targets: {Cloth: cloth_1, Sink: sink_1, SprayBottle: spraybottle_1, Toilet: toilet_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: cloth_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, cloth_1], [PickupObject, cloth_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
  - trigger: {at_step: 17}
    kind: other_carrier
    object: spraybottle_1
    actions: [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: cloth_1, in: sink_1}
  - {object: spraybottle_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1], [GoToObject, spraybottle_1],
     [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 37
notes: "Two placements (Pick Cloth; Put Cloth Sink; Pick SprayBottle; Put SprayBottle Toilet); before the ego starts the human moves cloth_1 from drawer_1 to shelf_1; at ego step 17 the human moves spraybottle_1 from bathtub_1 to countertop_1."
