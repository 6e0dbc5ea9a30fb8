include: [_common.yaml]
id: gen_bathroom_2_t5
ego: {position: [2.25, 1.25], heading_deg: 90}
human: {position: [1.0, 0.5], heading_deg: 90}
instructions:
  clear: "First pick up the candle and place it on the shelf. Next, pick up the soap bar from the toilet and place it in the bathtub."
  medium: "Could you put the candle on the shelf and the soap bar from the toilet in the bathtub?"
  vague: "Things are all over the place in the bathroom. The thing I light in the evening should be on the shelf, and I'd like the soap I wash my hands with from the toilet in the bathtub too."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Shelf]
  - [Pick, SoapBar]
  - [Put, SoapBar, Bathtub]
targets: {Candle: candle_1, Shelf: shelf_1, SoapBar: soapbar_2, Bathtub: bathtub_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: soapbar_2
    actions: [[GoToObject, soapbar_2], [PickupObject, soapbar_2], [GoToObject, drawer_1], [OpenObject, drawer_1],
              [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: true
goal:
  - {object: candle_1, "on": shelf_1}
  - {object: soapbar_2, in: bathtub_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, SoapBar]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbar_2], [PickupObject, soapbar_2]]
  # [Put, SoapBar, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
expert_steps: 18
notes: "Two placements (Pick Candle; Put Candle Shelf; Pick SoapBar; Put SoapBar Bathtub); after sub-goal 1 the human shuts soapbar_2 away in drawer_1 (from toilet_1)."
