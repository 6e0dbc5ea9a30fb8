include: [_common.yaml]
id: kitchen_3_v3_t4
ego: {position: [3.75, 1.5], heading_deg: 180}
human: {position: [1.25, 0.75], heading_deg: 180}
instructions:
  clear: "Take the lettuce and place it in the pot. After that, pick up the fork and hold on to it."
  medium: "Please set the lettuce in the pot; after that, I'd like you to hold the fork."
  vague: "The head of salad should be in the pot. After that I'll need something to eat with, so please keep it in hand."
subgoals:
  - [Pick, Lettuce]
  - [Put, Lettuce, Pot]
  - [Pick, Fork]
targets: {Lettuce: lettuce_1, Pot: pot_1, Fork: fork_1}
external_agent:
  - trigger: {at_step: 18}
    kind: moved_receptacle
    object: fork_1
    actions: [[GoToObject, plate_2], [PickupObject, plate_2], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: lettuce_1, in: pot_1}
  - {object: fork_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Lettuce]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, lettuce_1], [PickupObject, lettuce_1]]
  # [Put, Lettuce, Pot]
  - [[GoToObject, pot_1], [PutObject, pot_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1]]
expert_steps: 38
notes: "Place, then hold another (Pick Lettuce; Put Lettuce Pot; Pick Fork); at ego step 18 the human carries plate_2 (with fork_1) from diningtable_1 to countertop_1."
