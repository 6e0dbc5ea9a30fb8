include: [_common.yaml]
id: kitchen_2_t3
ego: {position: [2.0, 2.5], heading_deg: 90}
human: {position: [4.5, 2.75], heading_deg: 0}
instructions:
  clear: "Open the microwave, pick up the tomato, put it in the microwave, and close the microwave."
  medium: "Can you put the tomato away in the microwave and close it afterwards?"
  vague: "It's time to put the tomato for the salad away in the microwave; make sure it's shut afterwards."
subgoals:
  - [Open, Microwave]
  - [Pick, Tomato]
  - [Put, Tomato, Microwave]
  - [Close, Microwave]
targets: {Microwave: microwave_1, Tomato: tomato_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: tomato_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, tomato_1], [PickupObject, tomato_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: tomato_1, in: microwave_1}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Tomato]
  - [[GoToObject, tomato_1], [PickupObject, tomato_1]]
  # [Put, Tomato, Microwave]
  - [[GoToObject, microwave_1], [PutObject, microwave_1]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 19
notes: "Open, put in, close (Open Microwave; Pick Tomato; Put Tomato Microwave; Close Microwave); before the ego starts the human moves tomato_1 from fridge_1 to shelf_1."
