include: [_common.yaml]
id: kitchen_3_t3
ego: {position: [3.5, 1.5], heading_deg: 90}
human: {position: [1.0, 0.75], heading_deg: 270}
instructions:
  clear: "Take the pot and put it in the cabinet."
  medium: "Could you put the pot in the cabinet?"
  vague: "I left the soup pot somewhere in the kitchen; please help me find it and leave it in the cabinet."
subgoals:
  - [Pick, Pot]
  - [Put, Pot, Cabinet]
targets: {Pot: pot_1, Cabinet: cabinet_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: pot_1, in: cabinet_1}
expert:  # one block per sub-goal
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 23
notes: "Pick and place (Pick Pot; Put Pot Cabinet); before the ego starts the human moves pot_1 from stove_1 to shelf_1."
