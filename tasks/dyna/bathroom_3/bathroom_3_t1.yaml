include: [_common.yaml]
id: bathroom_3_t1
ego: {position: [1.5, 1.75], heading_deg: 90}
human: {position: [2.0, 1.5], heading_deg: 180}
instructions:
  clear: "Pick up the hand towel and put it in the bathtub, then pick up the candle and keep holding it."
  medium: "Please set the hand towel in the bathtub; after that, I'd like you to hold the candle."
  vague: "Once the small towel for my hands is in the bathtub, could you hold on to something to light for me?"
subgoals:
  - [Pick, HandTowel]
  - [Put, HandTowel, Bathtub]
  - [Pick, Candle]
targets: {HandTowel: handtowel_1, Bathtub: bathtub_1, Candle: candle_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: handtowel_1, in: bathtub_1}
  - {object: candle_1, held: true}
expert:  # one block per sub-goal
  # [Pick, HandTowel]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, handtowel_1],
     [PickupObject, handtowel_1]]
  # [Put, HandTowel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
expert_steps: 19
notes: "Place, then hold another (Pick HandTowel; Put HandTowel Bathtub; Pick Candle); before the ego starts the human shifts candle_1 to another spot on countertop_1."
