include: [_common.yaml]
id: bathroom_2_t2
ego: {position: [1.75, 1.5], heading_deg: 270}
human: {position: [1.5, 2.5], heading_deg: 90}
instructions:
  clear: "Pick up the candle and put it on the toilet, then pick up the towel and put it in the bathtub."
  medium: "Could you put the candle on the toilet and the towel in the bathtub?"
  vague: "Things are all over the place in the bathroom. The thing I light in the evening should be on the toilet, and I'd like the big towel for after a bath in the bathtub too."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Toilet]
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
targets: {Candle: candle_1, Toilet: toilet_1, Towel: towel_1, Bathtub: bathtub_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: candle_1, "on": toilet_1}
  - {object: towel_1, in: bathtub_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
expert_steps: 22
notes: "Two placements (Pick Candle; Put Candle Toilet; Pick Towel; Put Towel Bathtub); before the ego starts the human moves candle_1 from bathtub_1 to shelf_1."
