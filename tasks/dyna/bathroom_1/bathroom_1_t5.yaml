include: [_common.yaml]
id: bathroom_1_t5
ego: {position: [0.75, 1.75], heading_deg: 0}
human: {position: [2.5, 1.25], heading_deg: 180}
instructions:
  clear: "First pick up the hand towel and place it in the bathtub. Next, pick up the candle and place it on the toilet."
  medium: "Could you put the hand towel in the bathtub and the candle on the toilet?"
  vague: "Before I sit down, I'd like the small towel for my hands in the bathtub and the thing I light in the evening on the toilet."
subgoals:
  - [Pick, HandTowel]
  - [Put, HandTowel, Bathtub]
  - [Pick, Candle]
  - [Put, Candle, Toilet]
targets: {HandTowel: handtowel_1, Bathtub: bathtub_1, Candle: candle_1, Toilet: toilet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: handtowel_1, in: bathtub_1}
  - {object: candle_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, HandTowel]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, handtowel_1],
     [PickupObject, handtowel_1]]
  # [Put, HandTowel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 18
notes: "Two placements (Pick HandTowel; Put HandTowel Bathtub; Pick Candle; Put Candle Toilet); after sub-goal 1 the human shifts candle_1 to another spot on countertop_1."
