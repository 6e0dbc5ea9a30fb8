include: [_common.yaml]
id: bathroom_2_t5
ego: {position: [2.25, 2.0], heading_deg: 0}
human: {position: [1.25, 1.5], heading_deg: 90}
instructions:
  clear: "First pick up the tissue box and place it on the shelf. Next, pick up the candle and place it on the counter top."
  medium: "Please move the tissue box to the shelf, and after that the candle to the counter."
  vague: "Things are all over the place in the bathroom. The box of tissues should be on the shelf, and I'd like the thing I light in the evening on the counter too."
subgoals:
  - [Pick, TissueBox]
  - [Put, TissueBox, Shelf]
  - [Pick, Candle]
  - [Put, Candle, CounterTop]
targets: {TissueBox: tissuebox_1, Shelf: shelf_1, Candle: candle_1, CounterTop: countertop_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: tissuebox_1
    actions: [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1], [GoToObject, toilet_1], [PutObject, toilet_1]]
    seen_in_expert_run: false
goal:
  - {object: tissuebox_1, "on": shelf_1}
  - {object: candle_1, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 20
notes: "Two placements (Pick TissueBox; Put TissueBox Shelf; Pick Candle; Put Candle CounterTop); before the ego starts the human moves tissuebox_1 from countertop_1 to toilet_1."
