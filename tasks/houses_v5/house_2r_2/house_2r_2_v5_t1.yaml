include: [_common.yaml]
id: house_2r_2_v5_t1
ego: {position: [5.0, 2.75], heading_deg: 0}
human: {position: [8.0, 0.75], heading_deg: 90}
instructions:
  clear: "Open the drawer, then pick up the butter knife and put it in the drawer. Leave the drawer open."
  medium: "Please put the butter knife in the drawer and leave the drawer open."
  vague: "I'd like the little knife for butter in the drawer, and leave it open so I can check on it."
subgoals:
  - [Open, Drawer]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Drawer]
targets: {Drawer: drawer_1, ButterKnife: butterknife_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: butterknife_1
    actions: [[GoToObject, butterknife_1], [PickupObject, butterknife_1], [GoToObject, sidetable_1],
              [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: butterknife_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 86
notes: "Open and put in (Open Drawer; Pick ButterKnife; Put ButterKnife Drawer); before the ego starts the human carries butterknife_1 from countertop_1 in the kitchen to sidetable_1 in the living room."
