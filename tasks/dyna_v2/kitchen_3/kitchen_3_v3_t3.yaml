include: [_common.yaml]
id: kitchen_3_v3_t3
ego: {position: [3.25, 1.75], heading_deg: 270}
human: {position: [1.0, 0.75], heading_deg: 270}
instructions:
  clear: "Open the cabinet, pick up the pot, put it in the cabinet, and close the cabinet."
  medium: "Please store the pot in the cabinet; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put the soup pot away in the cabinet; make sure it's shut afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, Pot]
  - [Put, Pot, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, Pot: pot_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: false
goal:
  - {object: pot_1, in: cabinet_1}
  - {object: cabinet_1, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Pot]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_1], [CloseObject, cabinet_1]]
expert_steps: 48
notes: "Open, put in, close (Open Cabinet; Pick Pot; Put Pot Cabinet; Close Cabinet); before the ego starts the human shuts pot_1 away in fridge_1 (from stove_1)."
