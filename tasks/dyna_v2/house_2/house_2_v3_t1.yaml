include: [_common.yaml]
id: house_2_v3_t1
ego: {position: [2.5, 3.5], heading_deg: 0}
human: {position: [7.0, 0.75], heading_deg: 270}
instructions:
  clear: "Open the cabinet, pick up the fork, put it in the cabinet, and close the cabinet."
  medium: "Please store the fork in the cabinet; you'll have to open it first, and shut it when you're done."
  vague: "The fork I eat with should be kept in the cabinet, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, Fork]
  - [Put, Fork, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, Fork: fork_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: fork_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, fork_1], [PickupObject, fork_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, coffeetable_1],
              [PutObject, coffeetable_1]]
    seen_in_expert_run: true
goal:
  - {object: fork_1, in: cabinet_1}
  - {object: cabinet_1, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_1], [CloseObject, cabinet_1]]
expert_steps: 55
notes: "Open, put in, close (Open Cabinet; Pick Fork; Put Fork Cabinet; Close Cabinet); before the ego starts the human carries fork_1 from drawer_1 in the kitchen to coffeetable_1 in the living room."
