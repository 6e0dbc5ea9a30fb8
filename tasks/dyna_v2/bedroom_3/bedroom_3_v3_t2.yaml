include: [_common.yaml]
id: bedroom_3_v3_t2
ego: {position: [3.0, 1.75], heading_deg: 0}
human: {position: [4.0, 3.5], heading_deg: 270}
instructions:
  clear: "Open the drawer, pick up the credit card, put it on the armchair, and then close the drawer."
  medium: "Please take the credit card from the drawer to the armchair, and close the drawer behind you."
  vague: "I don't want my card for paying in the drawer any more; it should be on the armchair. And don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, CreditCard]
  - [Put, CreditCard, ArmChair]
  - [Close, Drawer]
targets: {CreditCard: creditcard_1, Drawer: drawer_1, ArmChair: armchair_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: creditcard_1
    actions: [[GoToObject, creditcard_1], [PickupObject, creditcard_1], [GoToObject, sidetable_1],
              [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: creditcard_1, "on": armchair_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, CreditCard]
  - [[GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, ArmChair]
  - [[GoToObject, armchair_1], [PutObject, armchair_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 53
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick CreditCard; Put CreditCard ArmChair; Close Drawer); after sub-goal 1 the human shifts creditcard_1 a short way, from drawer_1 to sidetable_1."
