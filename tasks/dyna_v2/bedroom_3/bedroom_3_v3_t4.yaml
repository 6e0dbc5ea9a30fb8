include: [_common.yaml]
id: bedroom_3_v3_t4
ego: {position: [2.75, 2.5], heading_deg: 270}
human: {position: [4.25, 3.5], heading_deg: 270}
instructions:
  clear: "Open the drawer, pick up the CD, put it in the drawer, and close the drawer."
  medium: "Can you put the CD away in the drawer and close it afterwards?"
  vague: "My music disc should be kept in the drawer, and please don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, CD]
  - [Put, CD, Drawer]
  - [Close, Drawer]
targets: {Drawer: drawer_1, CD: cd_1}
external_agent:
  - trigger: {at_step: 28}
    kind: moved_receptacle
    object: cd_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, bed_1], [PutObject, bed_1]]
    seen_in_expert_run: false
goal:
  - {object: cd_1, in: drawer_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, CD]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cd_1], [PickupObject, cd_1], [GoToObject, cd_1],
     [PickupObject, cd_1]]
  # [Put, CD, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 68
notes: "Open, put in, close (Open Drawer; Pick CD; Put CD Drawer; Close Drawer); at ego step 28 the human carries box_1 (with cd_1) from dresser_1 to bed_1."
