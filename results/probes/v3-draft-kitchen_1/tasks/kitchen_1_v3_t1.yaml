include: [_common.yaml]
id: kitchen_1_v3_t1
ego: {position: [1.75, 3.0], heading_deg: 90}
human: {position: [3.0, 1.0], heading_deg: 0}
instructions:
  clear: "Take the knife and place it on the counter top next to the stove burner. After that, pick up the pot and hold on to it."
  medium: "Please set the knife on the counter top next to the stove; after that, I'd like you to hold the pot."
  vague: "The sharp knife should be on the counter next to the stove burner. After that I'll need something to cook soup in, so please keep it in hand."
subgoals:
  - [Pick, Knife]
  - [Put, Knife, CounterTop]
  - [Pick, Pot]
targets: {Knife: knife_1, CounterTop: countertop_2, Pot: pot_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: knife_1
    actions: [[GoToObject, knife_1], [PickupObject, knife_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: knife_1, "on": countertop_2}
  - {object: pot_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Knife]
  - [[GoToObject, knife_1], [PickupObject, knife_1]]
  # [Put, Knife, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
expert_steps: 24
notes: "Place, then hold another (Pick Knife; Put Knife CounterTop; Pick Pot); before the ego starts the human moves knife_1 from countertop_1 to shelf_1."
