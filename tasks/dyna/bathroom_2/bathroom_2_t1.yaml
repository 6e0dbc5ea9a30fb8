include: [_common.yaml]
id: bathroom_2_t1
ego: {position: [2.0, 1.0], heading_deg: 180}
human: {position: [1.75, 2.25], heading_deg: 0}
instructions:
  clear: "Pick up the candle and put it on the toilet, then pick up the soap bottle from the bathtub and put it in the drawer."
  medium: "I need the candle on the toilet and the soap bottle from the bathtub in the drawer, please."
  vague: "Let's tidy up: the thing I light in the evening goes on the toilet, and the liquid soap from the bathtub belongs in the drawer."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Toilet]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Drawer]
targets: {Candle: candle_1, Toilet: toilet_1, SoapBottle: soapbottle_2, Drawer: drawer_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: closed_receptacle
    object: soapbottle_2
    actions: [[GoToObject, soapbottle_2], [PickupObject, soapbottle_2], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: candle_1, "on": toilet_1}
  - {object: soapbottle_2, in: drawer_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, soapbottle_2], [PickupObject, soapbottle_2]]
  # [Put, SoapBottle, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 22
notes: "Two placements (Pick Candle; Put Candle Toilet; Pick SoapBottle; Put SoapBottle Drawer); after sub-goal 2 the human shuts soapbottle_2 away in cabinet_1 (from bathtub_1)."
