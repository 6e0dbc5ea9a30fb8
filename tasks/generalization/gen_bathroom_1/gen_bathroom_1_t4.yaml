include: [_common.yaml]
id: gen_bathroom_1_t4
ego: {position: [3.25, 1.75], heading_deg: 90}
human: {position: [2.0, 1.25], heading_deg: 180}
instructions:
  clear: "Pick up the towel and put it in the bathtub, then pick up the soap bottle and put it in the drawer."
  medium: "Could you put my towel in the bathtub and the soap bottle in the drawer?"
  vague: "Let's tidy up: the big towel for after a bath goes in the bathtub, and the liquid soap belongs in the drawer."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Drawer]
targets: {Towel: towel_1, Bathtub: bathtub_1, SoapBottle: soapbottle_1, Drawer: drawer_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: towel_1, in: bathtub_1}
  - {object: soapbottle_1, in: drawer_1}
expert:  # one block per sub-goal
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 19
notes: "Two placements (Pick Towel; Put Towel Bathtub; Pick SoapBottle; Put SoapBottle Drawer); after sub-goal 2 the human moves soapbottle_1 from toilet_1 to countertop_1."
