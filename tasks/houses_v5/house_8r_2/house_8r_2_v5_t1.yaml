include: [_common.yaml]
id: house_8r_2_v5_t1
ego: {position: [4.0, 1.25], heading_deg: 180}
human: {position: [2.5, 8.5], heading_deg: 90}
instructions:
  clear: "Open the cabinet next to the stove burner in the kitchen, pick up the pot, put it in the refrigerator, and then close the cabinet."
  medium: "Please take the pot from the cabinet next to the stove burner in the kitchen to the fridge, and close the cabinet behind you."
  vague: "I need the soup pot out of the cabinet next to the stove in the kitchen and in the fridge. Please shut the cabinet when you're done."
subgoals:
  - [Open, Cabinet]
  - [Pick, Pot]
  - [Put, Pot, Fridge]
  - [Close, Cabinet]
targets: {Pot: pot_1, Cabinet: cabinet_2, Fridge: fridge_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: pot_1
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, pot_1], [PickupObject, pot_1],
              [GoToObject, cabinet_2], [CloseObject, cabinet_2], [GoToObject, countertop_3],
              [PutObject, countertop_3]]
    seen_in_expert_run: false
goal:
  - {object: pot_1, in: fridge_1}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [PutObject, fridge_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 139
notes: "Take out of a closed receptacle, close it (Open Cabinet; Pick Pot; Put Pot Fridge; Close Cabinet); before the ego starts the human carries pot_1 from cabinet_2 in the kitchen to countertop_3 in the bathroom."
