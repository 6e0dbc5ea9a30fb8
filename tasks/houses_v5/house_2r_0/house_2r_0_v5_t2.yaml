include: [_common.yaml]
id: house_2r_0_v5_t2
ego: {position: [0.5, 1.75], heading_deg: 180}
human: {position: [11.25, 2.5], heading_deg: 90}
instructions:
  clear: "Take the newspaper and place it on the coffee table. After that, pick up the pot and hold on to it."
  medium: "Please set my newspaper on the coffee table; after that, I'd like you to hold the pot."
  vague: "Today's paper should be on the coffee table. After that I'll need something to cook soup in, so please keep it in hand."
subgoals:
  - [Pick, Newspaper]
  - [Put, Newspaper, CoffeeTable]
  - [Pick, Pot]
targets: {Newspaper: newspaper_1, CoffeeTable: coffeetable_1, Pot: pot_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, diningtable_1], [PutObject, diningtable_1]]
    seen_in_expert_run: false
goal:
  - {object: newspaper_1, "on": coffeetable_1}
  - {object: pot_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
expert_steps: 51
notes: "Place, then hold another (Pick Newspaper; Put Newspaper CoffeeTable; Pick Pot); after sub-goal 1 the human moves pot_1 from countertop_1 to diningtable_1."
