include: [_common.yaml]
id: kitchen_2_v3_t5
ego: {position: [2.5, 1.25], heading_deg: 270}
human: {position: [5.5, 2.75], heading_deg: 90}
instructions:
  clear: "First pick up the pot and place it in the cabinet next to the stove burner. Next, pick up the egg and place it in the refrigerator."
  medium: "Please move the pot to the cabinet next to the stove burner, and after that the egg to the refrigerator."
  vague: "Before I sit down, I'd like the soup pot in the cabinet next to the stove burner and the egg for breakfast in the fridge."
subgoals:
  - [Pick, Pot]
  - [Put, Pot, Cabinet]
  - [Pick, Egg]
  - [Put, Egg, Fridge]
targets: {Pot: pot_1, Cabinet: cabinet_1, Egg: egg_1, Fridge: fridge_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: egg_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: pot_1, in: Cabinet}
  - {object: egg_1, in: fridge_1}
expert:  # one block per sub-goal
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [PutObject, fridge_1]]
expert_steps: 59
notes: "Two placements (Pick Pot; Put Pot Cabinet; Pick Egg; Put Egg Fridge); after sub-goal 2 the human moves egg_1 from bowl_1 to shelf_1."
