include: [_common.yaml]
id: gen_bathroom_1_t5
ego: {position: [2.0, 2.0], heading_deg: 90}
human: {position: [1.5, 1.5], heading_deg: 90}
instructions:
  clear: "Open the drawer, then pick up the soap bottle and put it in the drawer. Leave the drawer open."
  medium: "Could you open the drawer and put the soap bottle inside? You can leave it open."
  vague: "The liquid soap needs to go in the drawer; just leave the drawer open afterwards."
subgoals:
  - [Open, Drawer]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Drawer]
targets: {Drawer: drawer_1, SoapBottle: soapbottle_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: soapbottle_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 17
notes: "Open and put in (Open Drawer; Pick SoapBottle; Put SoapBottle Drawer); after sub-goal 1 the human moves soapbottle_1 from toilet_1 to shelf_1."
