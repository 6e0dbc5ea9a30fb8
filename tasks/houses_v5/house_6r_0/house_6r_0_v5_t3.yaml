include: [_common.yaml]
id: house_6r_0_v5_t3
ego: {position: [1.75, 2.5], heading_deg: 180}
human: {position: [3.0, 8.75], heading_deg: 90}
instructions:
  clear: "Open the refrigerator and pick up the butter knife. Put it in the drawer next to the stove burner in the kitchen, then close the refrigerator."
  medium: "Please take the butter knife from the refrigerator to the drawer next to the stove burner in the kitchen, and close the refrigerator behind you."
  vague: "I don't want the little knife for butter in the refrigerator any more; it should be in the drawer next to the stove in the kitchen. And don't leave the refrigerator open."
subgoals:
  - [Open, Fridge]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Drawer]
  - [Close, Fridge]
targets: {ButterKnife: butterknife_1, Fridge: fridge_1, Drawer: drawer_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: butterknife_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, butterknife_1],
              [PickupObject, butterknife_1], [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, desk_2],
              [PutObject, desk_2]]
    seen_in_expert_run: false
goal:
  - {object: butterknife_1, in: Drawer}
  - {object: fridge_1, open: false}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Fridge]
  - [[GoToObject, fridge_1], [CloseObject, fridge_1]]
expert_steps: 143
notes: "Take out of a closed receptacle, close it (Open Fridge; Pick ButterKnife; Put ButterKnife Drawer; Close Fridge); before the ego starts the human carries butterknife_1 from plate_1 in the kitchen to desk_2 in the bedroom."
