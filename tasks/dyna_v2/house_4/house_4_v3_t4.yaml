include: [_common.yaml]
id: house_4_v3_t4
ego: {position: [2.75, 3.0], heading_deg: 180}
human: {position: [7.0, 1.5], heading_deg: 90}
instructions:
  clear: "First pick up the vase and place it on the shelf in the living room. Next, pick up the credit card and place it on the dresser in the living room."
  medium: "Please move the vase to the shelf in the living room, and after that the credit card to the dresser in the living room."
  vague: "Before I sit down, I'd like the flower vase on the shelf in the living room and my card for paying on the dresser in the living room."
subgoals:
  - [Pick, Vase]
  - [Put, Vase, Shelf]
  - [Pick, CreditCard]
  - [Put, CreditCard, Dresser]
targets: {Vase: vase_1, Shelf: shelf_1, CreditCard: creditcard_1, Dresser: dresser_1}
external_agent:
  - trigger: {at_step: 12}
    kind: moved_receptacle
    object: creditcard_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: vase_1, "on": Shelf}
  - {object: creditcard_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 57
notes: "Two placements (Pick Vase; Put Vase Shelf; Pick CreditCard; Put CreditCard Dresser); at ego step 12 the human carries box_1 (with creditcard_1) from sidetable_1 to tvstand_1."
