include: [_common.yaml]
id: gen_living_room_2_t5
ego: {position: [4.0, 1.5], heading_deg: 270}
human: {position: [4.0, 3.75], heading_deg: 270}
instructions:
  clear: "Take the credit card and place it on the side table next to the TV stand. After that, pick up the laptop and hold on to it."
  medium: "Please set my credit card on the side table next to the TV stand; after that, I'd like you to hold my laptop."
  vague: "My card for paying should be on the side table next to the TV stand. After that I'll need something to work on, so please keep it in hand."
subgoals:
  - [Pick, CreditCard]
  - [Put, CreditCard, SideTable]
  - [Pick, Laptop]
targets: {CreditCard: creditcard_1, SideTable: sidetable_2, Laptop: laptop_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: closed_receptacle
    object: laptop_1
    actions: [[GoToObject, laptop_1], [PickupObject, laptop_1], [GoToObject, cabinet_1], [OpenObject, cabinet_1],
              [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: creditcard_1, "on": sidetable_2}
  - {object: laptop_1, held: true}
expert:  # one block per sub-goal
  # [Pick, CreditCard]
  - [[GoToObject, creditcard_1], [PickupObject, creditcard_1]]
  # [Put, CreditCard, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
  # [Pick, Laptop]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, laptop_1], [PickupObject, laptop_1]]
expert_steps: 36
notes: "Place, then hold another (Pick CreditCard; Put CreditCard SideTable; Pick Laptop); after sub-goal 2 the human shuts laptop_1 away in cabinet_1 (from sidetable_1)."
