include: [_common.yaml]
id: gen_bathroom_1_t2
ego: {position: [1.75, 2.0], heading_deg: 90}
human: {position: [2.25, 1.0], heading_deg: 270}
instructions:
  clear: "Open the drawer. Then pick up the soap bottle and put it inside the drawer. Finally, close the drawer."
  medium: "Please store the soap bottle in the drawer; you'll have to open it first, and shut it when you're done."
  vague: "The liquid soap should be kept in the drawer, and please don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Drawer]
  - [Close, Drawer]
targets: {Drawer: drawer_1, SoapBottle: soapbottle_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: soapbottle_1, in: drawer_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 19
notes: "Open, put in, close (Open Drawer; Pick SoapBottle; Put SoapBottle Drawer; Close Drawer); after sub-goal 1 the human moves soapbottle_1 from toilet_1 to shelf_1."
