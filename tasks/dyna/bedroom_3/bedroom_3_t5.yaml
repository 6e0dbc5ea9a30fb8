include: [_common.yaml]
id: bedroom_3_t5
ego: {position: [3.5, 1.75], heading_deg: 270}
human: {position: [4.5, 3.75], heading_deg: 270}
instructions:
  clear: "Open the drawer, pick up the credit card, put it on the shelf, and then close the drawer."
  medium: "Please take my credit card from the drawer to the shelf, and close the drawer behind you."
  vague: "I don't want my card for paying in the drawer any more; it should be on the shelf. And don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, CreditCard]
  - [Put, CreditCard, Shelf]
  - [Close, Drawer]
targets: {CreditCard: creditcard_1, Drawer: drawer_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: creditcard_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, creditcard_1],
              [PickupObject, creditcard_1], [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, box_1],
              [OpenObject, box_1], [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: creditcard_1, "on": shelf_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, CreditCard]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 73
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick CreditCard; Put CreditCard Shelf; Close Drawer); before the ego starts the human shuts creditcard_1 away in box_1 (from drawer_1)."
