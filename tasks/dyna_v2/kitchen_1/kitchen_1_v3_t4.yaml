include: [_common.yaml]
id: kitchen_1_v3_t4
ego: {position: [0.25, 2.75], heading_deg: 270}
human: {position: [4.0, 0.75], heading_deg: 0}
instructions:
  clear: "Open the cabinet, then pick up the fork and put it in the cabinet. Leave the cabinet open."
  medium: "Could you open the cabinet and put the fork inside? You can leave it open."
  vague: "I'd like the fork I eat with in the cabinet, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, Fork]
  - [Put, Fork, Cabinet]
targets: {Cabinet: cabinet_1, Fork: fork_1}
external_agent:
  - trigger: {at_step: 20}
    kind: moved_receptacle
    object: fork_1
    actions: [[GoToObject, plate_1], [PickupObject, plate_1], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: fork_1, in: cabinet_1}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1], [GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 44
notes: "Open and put in (Open Cabinet; Pick Fork; Put Fork Cabinet); at ego step 20 the human carries plate_1 (with fork_1) from diningtable_1 to countertop_1."
