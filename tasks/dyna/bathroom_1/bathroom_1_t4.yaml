include: [_common.yaml]
id: bathroom_1_t4
ego: {position: [1.75, 1.0], heading_deg: 90}
human: {position: [2.25, 1.25], heading_deg: 180}
instructions:
  clear: "Open the drawer, then pick up the soap bottle and put it in the drawer. Leave the drawer open."
  medium: "Please put the soap bottle in the drawer and leave the drawer open."
  vague: "The liquid soap needs to go in the drawer; just leave the drawer open afterwards."
subgoals:
  - [Open, Drawer]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Drawer]
targets: {Drawer: drawer_1, SoapBottle: soapbottle_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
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
expert_steps: 20
notes: "Open and put in (Open Drawer; Pick SoapBottle; Put SoapBottle Drawer); before the ego starts the human moves soapbottle_1 from countertop_1 to bathtub_1."
