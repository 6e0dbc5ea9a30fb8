include: [_common.yaml]
id: gen_bathroom_1_t1
ego: {position: [2.75, 1.25], heading_deg: 180}
human: {position: [1.5, 1.75], heading_deg: 90}
instructions:
  clear: "Take the towel and place it in the bathtub. After that, pick up the soap bottle and hold on to it."
  medium: "Please set my towel in the bathtub; after that, I'd like you to hold the soap bottle."
  vague: "The big towel for after a bath should be in the bathtub. After that I'll need a bottle of liquid soap, so please keep it in hand."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, SoapBottle]
targets: {Towel: towel_1, Bathtub: bathtub_1, SoapBottle: soapbottle_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, drawer_1],
              [OpenObject, drawer_1], [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: towel_1, in: bathtub_1}
  - {object: soapbottle_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
expert_steps: 18
notes: "Place, then hold another (Pick Towel; Put Towel Bathtub; Pick SoapBottle); after sub-goal 1 the human shuts soapbottle_1 away in drawer_1 (from toilet_1)."
