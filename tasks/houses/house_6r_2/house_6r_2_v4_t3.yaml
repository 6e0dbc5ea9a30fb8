include: [_common.yaml]
id: house_6r_2_v4_t3
ego: {position: [5.75, 0.25], heading_deg: 270}
human: {position: [4.25, 7.25], heading_deg: 90}
instructions:
  clear: "Open the drawer next to the coffee machine in the kitchen, pick up the fork, put it in the pan, and then close the drawer."
  medium: "Could you get the fork out of the drawer next to the coffee maker in the kitchen, put it in the pan, and shut the drawer again?"
  vague: "I need the fork I eat with out of the drawer next to the coffee machine in the kitchen and in the pan. Please shut the drawer when you're done."
subgoals:
  - [Open, Drawer]
  - [Pick, Fork]
  - [Put, Fork, Pan]
  - [Close, Drawer]
targets: {Fork: fork_1, Drawer: drawer_1, Pan: pan_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: fork_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, fork_1], [PickupObject, fork_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, dresser_1], [PutObject, dresser_1]]
    seen_in_expert_run: false
goal:
  - {object: fork_1, in: pan_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 168
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick Fork; Put Fork Pan; Close Drawer); before the ego starts the human carries fork_1 from drawer_1 in the kitchen to dresser_1 in the living room."
