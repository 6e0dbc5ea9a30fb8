include: [_common.yaml]
id: kitchen_1_v3_t4
ego: {position: [0.25, 3.0], heading_deg: 270}
human: {position: [3.75, 1.25], heading_deg: 270}
instructions:
  clear: "Pick up the bread and put it in the pot, then pick up the fork and put it in the sink."
  medium: "Could you put the bread in the pot and the fork in the sink?"
  vague: "Before I sit down, I'd like the loaf in the pot and the fork I eat with in the sink."
subgoals:
  - [Pick, Bread]
  - [Put, Bread, Pot]
  - [Pick, Fork]
  - [Put, Fork, Sink]
targets: {Bread: bread_1, Pot: pot_1, Fork: fork_1, Sink: sink_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: bread_1
    actions: [[GoToObject, bread_1], [PickupObject, bread_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: false
  - trigger: {at_step: 22}
    kind: moved_receptacle
    object: fork_1
    actions: [[GoToObject, plate_1], [PickupObject, plate_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: true
goal:
  - {object: bread_1, in: pot_1}
  - {object: fork_1, in: sink_1}
expert:  # one block per sub-goal
  # [Pick, Bread]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, Pot]
  - [[GoToObject, pot_1], [PutObject, pot_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1], [GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
expert_steps: 39
notes: "Two placements (Pick Bread; Put Bread Pot; Pick Fork; Put Fork Sink); before the ego starts the human shifts bread_1 a short way, from countertop_1 to fridge_1; at ego step 22 the human carries plate_1 (with fork_1) from diningtable_1 to countertop_2."
