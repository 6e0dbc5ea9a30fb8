include: [_common.yaml]
id: bathroom_5_v3_t1
ego: {position: [3.75, 3.0], heading_deg: 90}
human: {position: [1.5, 2.0], heading_deg: 90}
instructions:
  clear: "First pick up the soap bottle and place it in the drawer. Next, pick up the tissue box and place it on the toilet."
  medium: "Could you put the soap bottle in the drawer and the tissue box on the toilet?"
  vague: "Let's tidy up: the liquid soap goes in the drawer, and the box of tissues belongs on the toilet."
subgoals:
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Drawer]
  - [Pick, TissueBox]
  - [Put, TissueBox, Toilet]
targets: {SoapBottle: soapbottle_1, Drawer: drawer_1, TissueBox: tissuebox_1, Toilet: toilet_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: false
goal:
  - {object: soapbottle_1, in: drawer_1}
  - {object: tissuebox_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [PutObject, drawer_1]]
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 39
notes: "Two placements (Pick SoapBottle; Put SoapBottle Drawer; Pick TissueBox; Put TissueBox Toilet); before the ego starts the human moves soapbottle_1 from toilet_1 to bathtub_1."
