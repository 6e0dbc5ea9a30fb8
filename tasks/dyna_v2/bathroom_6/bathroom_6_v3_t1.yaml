include: [_common.yaml]
id: bathroom_6_v3_t1
ego: {position: [2.75, 1.5], heading_deg: 270}
human: {position: [1.75, 1.0], heading_deg: 180}
instructions:
  clear: "First pick up the cloth and place it in the bathtub. Next, pick up the spray bottle and place it on the toilet."
  medium: "Please move the cloth to the bathtub, and after that the spray bottle to the toilet."
  vague: "Before I sit down, I'd like the cleaning rag in the bathtub and the cleaning spray on the toilet."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Bathtub]
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Toilet]
targets: {Cloth: cloth_1, Bathtub: bathtub_1, SprayBottle: spraybottle_1, Toilet: toilet_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: cloth_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, cloth_1], [PickupObject, cloth_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: false
goal:
  - {object: cloth_1, in: bathtub_1}
  - {object: spraybottle_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 36
notes: "Two placements (Pick Cloth; Put Cloth Bathtub; Pick SprayBottle; Put SprayBottle Toilet); before the ego starts the human moves cloth_1 from drawer_1 to sink_1."
