include: [_common.yaml]
id: house_3_v3_t1
ego: {position: [2.25, 3.25], heading_deg: 180}
human: {position: [7.25, 1.0], heading_deg: 270}
instructions:
  clear: "Open the drawer, pick up the fork, put it in the cabinet, and then close the drawer."
  medium: "Please take the fork from the drawer to the cabinet, and close the drawer behind you."
  vague: "I don't want the fork I eat with in the drawer any more; it should be in the cabinet. And don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, Fork]
  - [Put, Fork, Cabinet]
  - [Close, Drawer]
targets: {Fork: fork_1, Drawer: drawer_1, Cabinet: cabinet_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: fork_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, fork_1], [PickupObject, fork_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, dresser_1], [PutObject, dresser_1]]
    seen_in_expert_run: false
goal:
  - {object: fork_1, in: cabinet_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 95
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick Fork; Put Fork Cabinet; Close Drawer); before the ego starts the human carries fork_1 from drawer_1 in the kitchen to dresser_1 in the living room."
