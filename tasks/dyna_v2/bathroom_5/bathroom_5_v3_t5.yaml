include: [_common.yaml]
id: bathroom_5_v3_t5
ego: {position: [3.25, 2.5], heading_deg: 270}
human: {position: [2.25, 2.5], heading_deg: 270}
instructions:
  clear: "First pick up the toilet paper and place it on the toilet. Next, pick up the soap bottle and place it on the counter top."
  medium: "I need the toilet paper on the toilet and the soap bottle on the counter, please."
  vague: "Things are all over the place in the bathroom. The spare roll should be on the toilet, and I'd like the liquid soap on the counter too."
subgoals:
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, Toilet]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, CounterTop]
targets: {ToiletPaper: toiletpaper_1, Toilet: toilet_1, SoapBottle: soapbottle_1, CounterTop: countertop_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: false
goal:
  - {object: toiletpaper_1, "on": toilet_1}
  - {object: soapbottle_1, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, ToiletPaper]
  - [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1]]
  # [Put, ToiletPaper, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 42
notes: "Two placements (Pick ToiletPaper; Put ToiletPaper Toilet; Pick SoapBottle; Put SoapBottle CounterTop); after sub-goal 1 the human moves soapbottle_1 from toilet_1 to bathtub_1."
