include: [_common.yaml]
id: kitchen_1_v3_t5
ego: {position: [1.25, 2.5], heading_deg: 180}
human: {position: [3.75, 1.0], heading_deg: 0}
instructions:
  clear: "Open the drawer and pick up the butter knife. Put it in the pan, then close the drawer."
  medium: "Could you get the butter knife out of the drawer, put it in the pan, and shut the drawer again?"
  vague: "I need the little knife for butter out of the drawer and in the pan. Please shut the drawer when you're done."
subgoals:
  - [Open, Drawer]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Pan]
  - [Close, Drawer]
targets: {ButterKnife: butterknife_1, Drawer: drawer_1, Pan: pan_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: butterknife_1
    actions: [[GoToObject, butterknife_1], [PickupObject, butterknife_1], [GoToObject, shelf_1],
              [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: butterknife_1, in: pan_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 24
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick ButterKnife; Put ButterKnife Pan; Close Drawer); after sub-goal 1 the human moves butterknife_1 from drawer_1 to shelf_1."
