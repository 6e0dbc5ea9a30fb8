include: [_common.yaml]
id: living_room_2_v3_t4
ego: {position: [5.5, 4.0], heading_deg: 90}
human: {position: [2.0, 4.25], heading_deg: 0}
instructions:
  clear: "First pick up the tissue box and place it on the shelf next to the floor lamp. Next, pick up the credit card and place it on the coffee table."
  medium: "Could you put the tissue box on the shelf next to the floor lamp and the credit card on the coffee table?"
  vague: "Before I sit down, I'd like the box of tissues on the shelf next to the floor lamp and my card for paying on the coffee table."
subgoals:
  - [Pick, TissueBox]
  - [Put, TissueBox, Shelf]
  - [Pick, CreditCard]
  - [Put, CreditCard, CoffeeTable]
targets: {TissueBox: tissuebox_1, Shelf: shelf_2, CreditCard: creditcard_1, CoffeeTable: coffeetable_1}
external_agent:
  - trigger: {at_step: 20}
    kind: moved_receptacle
    object: creditcard_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: true
goal:
  - {object: tissuebox_1, "on": Shelf}
  - {object: creditcard_1, "on": coffeetable_1}
expert:  # one block per sub-goal
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, Shelf]
  - [[GoToObject, shelf_2], [PutObject, shelf_2]]
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
expert_steps: 69
notes: "Two placements (Pick TissueBox; Put TissueBox Shelf; Pick CreditCard; Put CreditCard CoffeeTable); at ego step 20 the human carries box_1 (with creditcard_1) from ottoman_1 to sofa_1."
