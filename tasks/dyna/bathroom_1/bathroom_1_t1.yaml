include: [_common.yaml]
id: bathroom_1_t1
ego: {position: [1.0, 1.5], heading_deg: 270}
human: {position: [2.25, 1.75], heading_deg: 180}
instructions:
  clear: "Pick up the candle and put it on the shelf, then pick up the spray bottle and put it on the counter top."
  medium: "Could you put the candle on the shelf and the spray bottle on the counter?"
  vague: "Before I sit down, I'd like the thing I light in the evening on the shelf and the cleaning spray on the counter top."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Shelf]
  - [Pick, SprayBottle]
  - [Put, SprayBottle, CounterTop]
targets: {Candle: candle_1, Shelf: shelf_1, SprayBottle: spraybottle_1, CounterTop: countertop_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, toilet_1], [PutObject, toilet_1]]
    seen_in_expert_run: false
goal:
  - {object: candle_1, "on": shelf_1}
  - {object: spraybottle_1, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 17
notes: "Two placements (Pick Candle; Put Candle Shelf; Pick SprayBottle; Put SprayBottle CounterTop); before the ego starts the human moves candle_1 from countertop_1 to toilet_1."
