include: [_common.yaml]
id: house_8r_0_v5_t4
ego: {position: [1.0, 1.5], heading_deg: 90}
human: {position: [3.75, 6.5], heading_deg: 270}
instructions:
  clear: "Open the cabinet next to the coffee machine in the kitchen, pick up the pot, put it in the cabinet, and close the cabinet."
  medium: "Please store the pot in the cabinet next to the coffee maker in the kitchen; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put the soup pot away in the cabinet next to the coffee machine in the kitchen; make sure it's shut afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, Pot]
  - [Put, Pot, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_2, Pot: pot_1}
external_agent:
  - trigger: {at_step: 13}
    kind: closed_receptacle
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: true
goal:
  - {object: pot_1, in: Cabinet}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Pot]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 56
notes: "Open, put in, close (Open Cabinet; Pick Pot; Put Pot Cabinet; Close Cabinet); at ego step 13 the human shuts pot_1 away in fridge_1 (from stove_1)."
