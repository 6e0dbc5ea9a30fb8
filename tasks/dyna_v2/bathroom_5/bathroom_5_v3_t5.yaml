include: [_common.yaml]
id: bathroom_5_v3_t5
ego: {position: [3.5, 3.25], heading_deg: 0}
human: {position: [1.75, 2.25], heading_deg: 90}
instructions:
  clear: "Open the drawer, pick up the soap bar from the drawer, put it on the toilet, and then close the drawer."
  medium: "Please take the soap bar from the drawer from the drawer to the toilet, and close the drawer behind you."
  vague: "I need the soap I wash my hands with from the drawer out of the drawer and on the toilet. Please shut the drawer when you're done."
subgoals:
  - [Open, Drawer]
  - [Pick, SoapBar]
  - [Put, SoapBar, Toilet]
  - [Close, Drawer]
targets: {SoapBar: soapbar_1, Drawer: drawer_1, Toilet: toilet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: soapbar_1
    actions: [[GoToObject, soapbar_1], [PickupObject, soapbar_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: soapbar_1, "on": toilet_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, SoapBar]
  - [[GoToObject, soapbar_1], [PickupObject, soapbar_1]]
  # [Put, SoapBar, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 40
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick SoapBar; Put SoapBar Toilet; Close Drawer); after sub-goal 1 the human moves soapbar_1 from drawer_1 to shelf_1."
