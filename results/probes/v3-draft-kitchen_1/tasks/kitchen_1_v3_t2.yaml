include: [_common.yaml]
id: kitchen_1_v3_t2
ego: {position: [1.0, 2.5], heading_deg: 90}
human: {position: [3.5, 1.75], heading_deg: 180}
instructions:
  clear: "Open the drawer, then pick up the fork and put it in the drawer. Leave the drawer open."
  medium: "Could you open the drawer and put the fork inside? You can leave it open."
  vague: "I'd like the fork I eat with in the drawer, and leave it open so I can check on it."
subgoals:
  - [Open, Drawer]
  - [Pick, Fork]
  - [Put, Fork, Drawer]
targets: {Drawer: drawer_1, Fork: fork_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: fork_1
    actions: [[GoToObject, fork_1], [PickupObject, fork_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: fork_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 23
notes: "Open and put in (Open Drawer; Pick Fork; Put Fork Drawer); after sub-goal 1 the human shifts fork_1 a short way, from plate_1 to shelf_1."
