include: [_common.yaml]
id: kitchen_1_v3_t3
ego: {position: [1.25, 2.5], heading_deg: 0}
human: {position: [3.0, 0.75], heading_deg: 270}
instructions:
  clear: "Pick up the fork and place it in the mug. Then pick up the mug and set it in the refrigerator."
  medium: "Could you drop the fork in the mug and carry the mug over to the refrigerator?"
  vague: "When you tidy up, the fork I eat with goes in the mug; then the mug can go in the refrigerator."
subgoals:
  - [Pick, Fork]
  - [Put, Fork, Mug]
  - [Pick, Mug]
  - [Put, Mug, Fridge]
targets: {Mug: mug_1, Fork: fork_1, Fridge: fridge_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: fork_1
    actions: [[GoToObject, fork_1], [PickupObject, fork_1], [GoToObject, cabinet_1], [OpenObject, cabinet_1],
              [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: fork_1, in: mug_1}
  - {object: mug_1, in: fridge_1}
expert:  # one block per sub-goal
  # [Pick, Fork]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Mug]
  - [[GoToObject, mug_1], [PutObject, mug_1]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [PutObject, fridge_1]]
expert_steps: 42
notes: "Nest into a movable receptacle and carry it (Pick Fork; Put Fork Mug; Pick Mug; Put Mug Fridge); before the ego starts the human shuts fork_1 away in cabinet_1 (from plate_1)."
