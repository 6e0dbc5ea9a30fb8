include: [_common.yaml]
id: kitchen_3_t1
ego: {position: [2.5, 0.75], heading_deg: 270}
human: {position: [0.75, 0.5], heading_deg: 0}
instructions:
  clear: "Open the refrigerator, pick up the tomato, put it in the refrigerator, and close the refrigerator."
  medium: "Please store the tomato in the fridge; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put the tomato for the salad away in the fridge; make sure it's shut afterwards."
subgoals:
  - [Open, Fridge]
  - [Pick, Tomato]
  - [Put, Tomato, Fridge]
  - [Close, Fridge]
targets: {Fridge: fridge_1, Tomato: tomato_1}
external_agent:
  - trigger: {before_start: true}
    kind: moved_receptacle
    object: tomato_1
    actions: [[GoToObject, bowl_1], [PickupObject, bowl_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: tomato_1, in: fridge_1}
  - {object: fridge_1, open: false}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Tomato]
  - [[GoToObject, tomato_1], [PickupObject, tomato_1]]
  # [Put, Tomato, Fridge]
  - [[GoToObject, fridge_1], [PutObject, fridge_1]]
  # [Close, Fridge]
  - [[GoToObject, fridge_1], [CloseObject, fridge_1]]
expert_steps: 51
notes: "Open, put in, close (Open Fridge; Pick Tomato; Put Tomato Fridge; Close Fridge); before the ego starts the human carries bowl_1 (with tomato_1) from countertop_4 to sink_1."
