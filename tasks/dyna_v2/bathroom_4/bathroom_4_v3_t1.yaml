include: [_common.yaml]
id: bathroom_4_v3_t1
ego: {position: [3.75, 0.75], heading_deg: 270}
human: {position: [1.5, 2.25], heading_deg: 0}
instructions:
  clear: "Open the drawer and pick up the soap bottle. Put it on the shelf, then close the drawer."
  medium: "Please take the soap bottle from the drawer to the shelf, and close the drawer behind you."
  vague: "I don't want the liquid soap in the drawer any more; it should be on the shelf. And don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Shelf]
  - [Close, Drawer]
targets: {SoapBottle: soapbottle_1, Drawer: drawer_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1],
              [PickupObject, soapbottle_1], [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: false
goal:
  - {object: soapbottle_1, "on": shelf_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 38
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick SoapBottle; Put SoapBottle Shelf; Close Drawer); before the ego starts the human moves soapbottle_1 from drawer_1 to bathtub_1."
