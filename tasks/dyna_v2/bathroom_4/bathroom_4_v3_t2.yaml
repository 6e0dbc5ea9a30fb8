include: [_common.yaml]
id: bathroom_4_v3_t2
ego: {position: [3.75, 1.25], heading_deg: 0}
human: {position: [0.75, 2.75], heading_deg: 90}
instructions:
  clear: "Pick up the candle from the counter top and put it on the shelf, then pick up the soap bar from the bathtub and put it on the counter top."
  medium: "I need the candle from the counter on the shelf and the soap bar from the bathtub on the counter, please."
  vague: "Before I sit down, I'd like the thing I light in the evening from the counter on the shelf and the soap I wash my hands with from the bathtub on the counter top."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Shelf]
  - [Pick, SoapBar]
  - [Put, SoapBar, CounterTop]
targets: {Candle: candle_1, Shelf: shelf_1, SoapBar: soapbar_2, CounterTop: countertop_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: soapbar_2
    actions: [[GoToObject, soapbar_2], [PickupObject, soapbar_2], [GoToObject, toilet_1], [PutObject, toilet_1]]
    seen_in_expert_run: false
goal:
  - {object: candle_1, "on": shelf_1}
  - {object: soapbar_2, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, SoapBar]
  - [[GoToObject, soapbar_2], [PickupObject, soapbar_2]]
  # [Put, SoapBar, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 43
notes: "Two placements (Pick Candle; Put Candle Shelf; Pick SoapBar; Put SoapBar CounterTop); after sub-goal 2 the human shifts soapbar_2 a short way, from bathtub_1 to toilet_1."
