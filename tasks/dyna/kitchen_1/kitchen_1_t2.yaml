include: [_common.yaml]
id: kitchen_1_t2
ego: {position: [1.75, 3.0], heading_deg: 90}
human: {position: [3.0, 1.0], heading_deg: 0}
instructions:
  clear: "Take the fork and place it in the sink. After that, pick up the pot and hold on to it."
  medium: "Could you put the fork in the sink and then grab the pot for me?"
  vague: "Once the fork I eat with is in the sink, could you hold on to something to cook soup in for me?"
subgoals:
  - [Pick, Fork]
  - [Put, Fork, Sink]
  - [Pick, Pot]
targets: {Fork: fork_1, Sink: sink_1, Pot: pot_1}
external_agent:
  - trigger: {before_start: true}
    kind: moved_receptacle
    object: fork_1
    actions: [[GoToObject, plate_1], [PickupObject, plate_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: fork_1, in: sink_1}
  - {object: pot_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
expert_steps: 21
notes: "Place, then hold another (Pick Fork; Put Fork Sink; Pick Pot); before the ego starts the human carries plate_1 (with fork_1) from diningtable_1 to shelf_1."
