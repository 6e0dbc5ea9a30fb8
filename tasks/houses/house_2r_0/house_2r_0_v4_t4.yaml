include: [_common.yaml]
id: house_2r_0_v4_t4
ego: {position: [0.5, 0.75], heading_deg: 270}
human: {position: [10.75, 2.0], heading_deg: 0}
instructions:
  clear: "Open the drawer, pick up the spoon, put it in the drawer, and close the drawer."
  medium: "Can you put the spoon away in the drawer and close it afterwards?"
  vague: "The spoon I stir my tea with should be kept in the drawer, and please don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, Spoon]
  - [Put, Spoon, Drawer]
  - [Close, Drawer]
targets: {Drawer: drawer_1, Spoon: spoon_1}
external_agent:
  - trigger: {at_step: 25}
    kind: moved_receptacle
    object: spoon_1
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, mug_1], [PickupObject, mug_1],
              [GoToObject, cabinet_2], [CloseObject, cabinet_2], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: false
goal:
  - {object: spoon_1, in: drawer_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Spoon]
  - [[GoToObject, spoon_1], [PickupObject, spoon_1]]
  # [Put, Spoon, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 58
notes: "Open, put in, close (Open Drawer; Pick Spoon; Put Spoon Drawer; Close Drawer); at ego step 25 the human carries mug_1 (with spoon_1) from cabinet_2 to shelf_2."
