include: [_common.yaml]
id: kitchen_1_v3_t4
ego: {position: [0.25, 2.75], heading_deg: 180}
human: {position: [3.0, 0.75], heading_deg: 270}
instructions:
  clear: "Open the cabinet. Then pick up the fork and put it inside the cabinet. Finally, close the cabinet."
  medium: "Can you put the fork away in the cabinet and close it afterwards?"
  vague: "The fork I eat with should be kept in the cabinet, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, Fork]
  - [Put, Fork, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, Fork: fork_1}
external_agent:
  - trigger: {at_step: 17}
    kind: moved_receptacle
    object: fork_1
    actions: [[GoToObject, plate_1], [PickupObject, plate_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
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
expert_steps: 52
notes: "Open, put in, close (Open Cabinet; Pick Fork; Put Fork Cabinet; Close Cabinet); at ego step 17 the human carries plate_1 (with fork_1) from diningtable_1 to shelf_1."
