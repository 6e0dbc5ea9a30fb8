include: [_common.yaml]
id: gen_bathroom_2_t1
ego: {position: [2.5, 1.75], heading_deg: 180}
human: {position: [1.25, 0.25], heading_deg: 0}
instructions:
  clear: "Pick up the cloth and put it in the bathtub, then pick up the soap bottle and put it on the toilet."
  medium: "I need the cloth in the bathtub and the soap bottle on the toilet, please."
  vague: "Before I sit down, I'd like the cleaning rag in the bathtub and the liquid soap on the toilet."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Bathtub]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Toilet]
targets: {Cloth: cloth_1, Bathtub: bathtub_1, SoapBottle: soapbottle_1, Toilet: toilet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1],
              [PickupObject, soapbottle_1], [GoToObject, drawer_1], [CloseObject, drawer_1],
              [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: cloth_1, in: bathtub_1}
  - {object: soapbottle_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 31
notes: "Two placements (Pick Cloth; Put Cloth Bathtub; Pick SoapBottle; Put SoapBottle Toilet); after sub-goal 1 the human moves soapbottle_1 from drawer_1 to countertop_1."
