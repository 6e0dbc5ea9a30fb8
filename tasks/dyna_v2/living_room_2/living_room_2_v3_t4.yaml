include: [_common.yaml]
id: living_room_2_v3_t4
ego: {position: [5.75, 3.0], heading_deg: 90}
human: {position: [1.5, 4.0], heading_deg: 90}
instructions:
  clear: "First pick up the candle and place it on the shelf next to the floor lamp. Next, pick up the credit card and place it on the coffee table."
  medium: "Could you put the candle on the shelf next to the floor lamp and my credit card on the coffee table?"
  vague: "Before I sit down, I'd like the thing I light in the evening on the shelf next to the floor lamp and my card for paying on the coffee table."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Shelf]
  - [Pick, CreditCard]
  - [Put, CreditCard, CoffeeTable]
targets: {Candle: candle_1, Shelf: shelf_2, CreditCard: creditcard_1, CoffeeTable: coffeetable_1}
external_agent:
  - trigger: {at_step: 19}
    kind: moved_receptacle
    object: creditcard_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: true
goal:
  - {object: candle_1, "on": Shelf}
  - {object: creditcard_1, "on": coffeetable_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Shelf]
  - [[GoToObject, shelf_2], [PutObject, shelf_2]]
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
expert_steps: 88
notes: "Two placements (Pick Candle; Put Candle Shelf; Pick CreditCard; Put CreditCard CoffeeTable); at ego step 19 the human carries box_1 (with creditcard_1) from ottoman_1 to sofa_1."
