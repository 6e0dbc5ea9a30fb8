include: [_common.yaml]
id: gen_kitchen_1_t3
ego: {position: [5.25, 1.75], heading_deg: 0}
human: {position: [1.5, 3.0], heading_deg: 180}
instructions:
  clear: "Open the microwave. Then pick up the tomato and put it inside the microwave. Finally, close the microwave."
  medium: "Please store the tomato in the microwave; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put the tomato for the salad away in the microwave; make sure it's shut afterwards."
subgoals:
  - [Open, Microwave]
  - [Pick, Tomato]
  - [Put, Tomato, Microwave]
  - [Close, Microwave]
targets: {Microwave: microwave_1, Tomato: tomato_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: tomato_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, tomato_1], [PickupObject, tomato_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: false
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
expert_steps: 50
notes: "Open, put in, close (Open Microwave; Pick Tomato; Put Tomato Microwave; Close Microwave); after sub-goal 1 the human moves tomato_1 from fridge_1 to sink_1."
