include: [_common.yaml]
id: bathroom_4_v3_t5
ego: {position: [3.75, 0.75], heading_deg: 180}
human: {position: [2.0, 2.75], heading_deg: 90}
instructions:
  clear: "Open the drawer and pick up the soap bottle. Put it on the toilet, then close the drawer."
  medium: "Please take the soap bottle from the drawer to the toilet, and close the drawer behind you."
  vague: "I don't want the liquid soap in the drawer any more; it should be on the toilet. And don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Toilet]
  - [Close, Drawer]
targets: {SoapBottle: soapbottle_1, Drawer: drawer_1, Toilet: toilet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: false
goal:
  - {object: soapbottle_1, "on": toilet_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 36
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick SoapBottle; Put SoapBottle Toilet; Close Drawer); after sub-goal 1 the human moves soapbottle_1 from drawer_1 to bathtub_1."
