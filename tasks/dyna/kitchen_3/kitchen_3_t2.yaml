include: [_common.yaml]
id: kitchen_3_t2
ego: {position: [2.25, 1.25], heading_deg: 270}
human: {position: [0.75, 1.0], heading_deg: 90}
instructions:
  clear: "Open the cabinet, pick up the fork, put it in the cabinet, and close the cabinet."
  medium: "Can you put the fork away in the cabinet and close it afterwards?"
  vague: "The fork I eat with should be kept in the cabinet, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, Fork]
  - [Put, Fork, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, Fork: fork_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: moved_receptacle
    object: fork_1
    actions: [[GoToObject, plate_2], [PickupObject, plate_2], [GoToObject, countertop_3], [PutObject, countertop_3]]
    seen_in_expert_run: false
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
expert_steps: 20
notes: "Open, put in, close (Open Cabinet; Pick Fork; Put Fork Cabinet; Close Cabinet); after sub-goal 1 the human carries plate_2 (with fork_1) from diningtable_1 to countertop_3."
