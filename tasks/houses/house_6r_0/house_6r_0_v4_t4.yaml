include: [_common.yaml]
id: house_6r_0_v4_t4
ego: {position: [1.75, 2.25], heading_deg: 90}
human: {position: [3.0, 8.0], heading_deg: 270}
instructions:
  clear: "Open the drawer next to the stove burner in the kitchen, pick up the butter knife, put it in the drawer, and close the drawer."
  medium: "Can you put the butter knife away in the drawer next to the stove in the kitchen and close it afterwards?"
  vague: "The little knife for butter should be kept in the drawer next to the stove burner in the kitchen, and please don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Drawer]
  - [Close, Drawer]
targets: {Drawer: drawer_1, ButterKnife: butterknife_1}
external_agent:
  - trigger: {at_step: 13}
    kind: moved_receptacle
    object: butterknife_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, plate_1], [PickupObject, plate_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: false
goal:
  - {object: butterknife_1, in: Drawer}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 47
notes: "Open, put in, close (Open Drawer; Pick ButterKnife; Put ButterKnife Drawer; Close Drawer); at ego step 13 the human carries plate_1 (with butterknife_1) from fridge_1 to shelf_2."
