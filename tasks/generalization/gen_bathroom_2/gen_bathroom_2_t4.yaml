include: [_common.yaml]
id: gen_bathroom_2_t4
ego: {position: [1.25, 2.0], heading_deg: 90}
human: {position: [1.25, 0.75], heading_deg: 90}
instructions:
  clear: "Take the cloth and place it in the bathtub. After that, pick up the candle and hold on to it."
  medium: "Please set the cloth in the bathtub; after that, I'd like you to hold the candle."
  vague: "Once the cleaning rag is in the bathtub, could you hold on to something to light for me?"
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Bathtub]
  - [Pick, Candle]
targets: {Cloth: cloth_1, Bathtub: bathtub_1, Candle: candle_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: cloth_1, in: bathtub_1}
  - {object: candle_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
expert_steps: 24
notes: "Place, then hold another (Pick Cloth; Put Cloth Bathtub; Pick Candle); after sub-goal 1 the human moves candle_1 from toilet_1 to shelf_1."
