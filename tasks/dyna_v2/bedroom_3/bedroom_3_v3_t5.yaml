include: [_common.yaml]
id: bedroom_3_v3_t5
ego: {position: [2.25, 2.25], heading_deg: 0}
human: {position: [4.0, 3.5], heading_deg: 90}
instructions:
  clear: "Open the drawer, pick up the cell phone, and put it in the drawer; leave the drawer open."
  medium: "Please put my cell phone in the drawer and leave the drawer open."
  vague: "I'd like my phone in the drawer, and leave it open so I can check on it."
subgoals:
  - [Open, Drawer]
  - [Pick, CellPhone]
  - [Put, CellPhone, Drawer]
targets: {Drawer: drawer_1, CellPhone: cellphone_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: cellphone_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 47
notes: "Open and put in (Open Drawer; Pick CellPhone; Put CellPhone Drawer); after sub-goal 1 the human moves cellphone_1 from sidetable_2 to shelf_1."
