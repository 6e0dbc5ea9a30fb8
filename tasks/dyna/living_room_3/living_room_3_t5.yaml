include: [_common.yaml]
id: living_room_3_t5
ego: {position: [1.5, 4.0], heading_deg: 180}
human: {position: [4.0, 1.25], heading_deg: 0}
instructions:
  clear: "Take the credit card and put it on the coffee table."
  medium: "My credit card belongs on the coffee table; could you take care of that?"
  vague: "I left my card for paying somewhere in the living room; please help me find it and leave it on the coffee table."
subgoals:
  - [Pick, CreditCard]
  - [Put, CreditCard, CoffeeTable]
targets: {CreditCard: creditcard_1, CoffeeTable: coffeetable_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: creditcard_1
    actions: [[GoToObject, creditcard_1], [PickupObject, creditcard_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: creditcard_1, "on": coffeetable_1}
expert:  # one block per sub-goal
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
expert_steps: 16
notes: "Pick and place (Pick CreditCard; Put CreditCard CoffeeTable); before the ego starts the human shuts creditcard_1 away in box_1 (from sidetable_1)."
