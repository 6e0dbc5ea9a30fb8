include: [_common.yaml]
id: house_2r_1_v5_t4
ego: {position: [4.0, 2.0], heading_deg: 270}
human: {position: [9.0, 3.75], heading_deg: 180}
instructions:
  clear: "Open the cabinet next to the TV stand in the living room, pick up the credit card from the box in the living room, put it in the cabinet, and close the cabinet."
  medium: "Can you put my credit card from the box in the living room away in the cabinet next to the TV stand in the living room and close it afterwards?"
  vague: "It's time to put my card for paying from the box away in the cabinet next to the TV stand in the living room; make sure it's shut afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, CreditCard]
  - [Put, CreditCard, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, CreditCard: creditcard_2}
external_agent:
  - trigger: {at_step: 28}
    kind: moved_receptacle
    object: creditcard_2
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
    seen_in_expert_run: true
goal:
  - {object: creditcard_2, in: Cabinet}
  - {object: cabinet_1, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_2], [PickupObject, creditcard_2],
     [GoToObject, creditcard_2], [PickupObject, creditcard_2]]
  # [Put, CreditCard, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_1], [CloseObject, cabinet_1]]
expert_steps: 48
notes: "Open, put in, close (Open Cabinet; Pick CreditCard; Put CreditCard Cabinet; Close Cabinet); at ego step 28 the human carries box_1 (with creditcard_2) from armchair_1 to coffeetable_1."
