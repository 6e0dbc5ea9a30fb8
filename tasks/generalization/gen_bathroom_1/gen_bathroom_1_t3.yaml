include: [_common.yaml]
id: gen_bathroom_1_t3
ego: {position: [3.0, 1.5], heading_deg: 90}
human: {position: [1.5, 1.75], heading_deg: 180}
instructions:
  clear: "First pick up the towel and place it in the bathtub. Next, pick up the soap bottle and place it on the counter top."
  medium: "I need the towel in the bathtub and the soap bottle on the counter top, please."
  vague: "Things are all over the place in the bathroom. The big towel for after a bath should be in the bathtub, and I'd like the liquid soap on the counter too."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, CounterTop]
targets: {Towel: towel_1, Bathtub: bathtub_1, SoapBottle: soapbottle_1, CounterTop: countertop_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, drawer_1],
              [OpenObject, drawer_1], [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: towel_1, in: bathtub_1}
  - {object: soapbottle_1, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 16
notes: "Two placements (Pick Towel; Put Towel Bathtub; Pick SoapBottle; Put SoapBottle CounterTop); after sub-goal 1 the human shuts soapbottle_1 away in drawer_1 (from toilet_1)."
