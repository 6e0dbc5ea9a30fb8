include: [_common.yaml]
id: bathroom_5_v3_t4
ego: {position: [3.0, 3.25], heading_deg: 270}
human: {position: [2.75, 1.75], heading_deg: 90}
instructions:
  clear: "Open the drawer, pick up the cloth, put it in the drawer, and close the drawer."
  medium: "Can you put the cloth away in the drawer and close it afterwards?"
  vague: "The cleaning rag should be kept in the drawer, and please don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, Cloth]
  - [Put, Cloth, Drawer]
  - [Close, Drawer]
targets: {Drawer: drawer_1, Cloth: cloth_1}
external_agent:
  - trigger: {at_step: 15}
    kind: other_carrier
    object: cloth_1
    actions: [[GoToObject, cloth_1], [PickupObject, cloth_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: cloth_1, in: drawer_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 36
notes: "Open, put in, close (Open Drawer; Pick Cloth; Put Cloth Drawer; Close Drawer); at ego step 15 the human moves cloth_1 from sink_1 to shelf_1."
