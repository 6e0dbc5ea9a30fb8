include: [_common.yaml]
id: gen_living_room_2_t1
ego: {position: [4.75, 1.0], heading_deg: 270}
human: {position: [3.0, 3.25], heading_deg: 180}
instructions:
  clear: "Open the cabinet. Then pick up the credit card and put it inside the cabinet. Finally, close the cabinet."
  medium: "Please store the credit card in the cabinet; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put my card for paying away in the cabinet; make sure it's shut afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, CreditCard]
  - [Put, CreditCard, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, CreditCard: creditcard_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: creditcard_1
    actions: [[GoToObject, creditcard_1], [PickupObject, creditcard_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: creditcard_1, in: cabinet_1}
  - {object: cabinet_1, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, CreditCard]
  - [[GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_1], [CloseObject, cabinet_1]]
expert_steps: 30
notes: "Open, put in, close (Open Cabinet; Pick CreditCard; Put CreditCard Cabinet; Close Cabinet); after sub-goal 1 the human moves creditcard_1 from armchair_1 to shelf_1."
