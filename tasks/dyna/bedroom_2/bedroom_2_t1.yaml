include: [_common.yaml]
id: bedroom_2_t1
ego: {position: [2.75, 1.0], heading_deg: 270}
human: {position: [2.25, 3.25], heading_deg: 180}
instructions:
  clear: "First pick up the credit card and place it on the shelf. Next, pick up the pillow and place it on the chair."
  medium: "I need the credit card on the shelf and the pillow on the chair, please."
  vague: "Before I sit down, I'd like my card for paying on the shelf and the cushion on the chair."
subgoals:
  - [Pick, CreditCard]
  - [Put, CreditCard, Shelf]
  - [Pick, Pillow]
  - [Put, Pillow, Chair]
targets: {CreditCard: creditcard_1, Shelf: shelf_1, Pillow: pillow_1, Chair: chair_1}
external_agent:
  - trigger: {before_start: true}
    kind: moved_receptacle
    object: creditcard_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: false
goal:
  - {object: creditcard_1, "on": shelf_1}
  - {object: pillow_1, "on": chair_1}
expert:  # one block per sub-goal
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Pillow]
  - [[GoToObject, pillow_1], [PickupObject, pillow_1]]
  # [Put, Pillow, Chair]
  - [[GoToObject, chair_1], [PutObject, chair_1]]
expert_steps: 31
notes: "Two placements (Pick CreditCard; Put CreditCard Shelf; Pick Pillow; Put Pillow Chair); before the ego starts the human carries box_1 (with creditcard_1) from dresser_1 to sidetable_1."
