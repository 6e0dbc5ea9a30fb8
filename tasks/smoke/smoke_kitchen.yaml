id: smoke_kitchen
benchmark_version: 1
scene: kitchen_1
category: kitchen
ego: {position: [4.0, 1.25], heading_deg: 180}
human: {position: [3.25, 1.0], heading_deg: 90}
instructions:
  clear: "Go to the pot, pick it up, and place it on the shelf."
  medium: "Would you mind bringing the pot to the shelf?"
  vague: "I left the soup pot somewhere in the kitchen; please help me find it and leave it on the shelf."
subgoals:
  - [Pick, Pot]
  - [Put, Pot, Shelf]
targets: {Pot: pot_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, diningtable_1], [PutObject, diningtable_1]]
    seen_in_expert_run: true
goal:
  - {object: pot_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 20
notes: "Pick and place (Pick Pot; Put Pot Shelf); before the ego starts the human moves pot_1 from stove_1 to diningtable_1."
