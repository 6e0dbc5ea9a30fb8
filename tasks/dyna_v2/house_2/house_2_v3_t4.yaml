include: [_common.yaml]
id: house_2_v3_t4
ego: {position: [3.25, 2.75], heading_deg: 270}
human: {position: [6.75, 1.25], heading_deg: 0}
instructions:
  clear: "Take the salt shaker and place it on the coffee table. After that, pick up the credit card and hold on to it."
  medium: "Please set the salt shaker on the coffee table; after that, I'd like you to hold my credit card."
  vague: "Once the salt is on the coffee table, could you hold on to something to pay with for me?"
subgoals:
  - [Pick, SaltShaker]
  - [Put, SaltShaker, CoffeeTable]
  - [Pick, CreditCard]
targets: {SaltShaker: saltshaker_1, CoffeeTable: coffeetable_1, CreditCard: creditcard_1}
external_agent:
  - trigger: {at_step: 19}
    kind: moved_receptacle
    object: creditcard_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: true
goal:
  - {object: saltshaker_1, "on": coffeetable_1}
  - {object: creditcard_1, held: true}
expert:  # one block per sub-goal
  # [Pick, SaltShaker]
  - [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
expert_steps: 37
notes: "Place, then hold another (Pick SaltShaker; Put SaltShaker CoffeeTable; Pick CreditCard); at ego step 19 the human carries box_1 (with creditcard_1) from sidetable_1 to tvstand_1."
