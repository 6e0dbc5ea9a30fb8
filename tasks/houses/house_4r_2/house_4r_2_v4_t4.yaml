include: [_common.yaml]
id: house_4r_2_v4_t4
ego: {position: [5.25, 2.5], heading_deg: 180}
human: {position: [3.0, 6.5], heading_deg: 90}
instructions:
  clear: "Open the drawer next to the dining table in the kitchen. Then pick up the fork from the cup in the kitchen and put it inside the drawer. Finally, close the drawer."
  medium: "Please store the fork from the cup in the kitchen in the drawer next to the dining table in the kitchen; you'll have to open it first, and shut it when you're done."
  vague: "The fork I eat with from the cup should be kept in the drawer next to the dining table in the kitchen, and please don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, Fork]
  - [Put, Fork, Drawer]
  - [Close, Drawer]
targets: {Drawer: drawer_1, Fork: fork_2}
external_agent:
  - trigger: {at_step: 11}
    kind: moved_receptacle
    object: fork_2
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, cup_1], [PickupObject, cup_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, coffeemachine_1],
              [PutObject, coffeemachine_1]]
    seen_in_expert_run: true
goal:
  - {object: fork_2, in: Drawer}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_2], [PickupObject, fork_2]]
  # [Put, Fork, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 66
notes: "Open, put in, close (Open Drawer; Pick Fork; Put Fork Drawer; Close Drawer); at ego step 11 the human carries cup_1 (with fork_2) from fridge_1 to coffeemachine_1."
