include: [_common.yaml]
id: gen_kitchen_1_t4
ego: {position: [4.5, 2.25], heading_deg: 0}
human: {position: [1.25, 3.0], heading_deg: 0}
instructions:
  clear: "Open the microwave, pick up the potato, put it on the counter top next to the microwave, and then close the microwave."
  medium: "Please take the potato from the microwave to the counter top next to the microwave, and close the microwave behind you."
  vague: "I don't want the potato for dinner in the microwave any more; it should be on the counter next to the microwave. And don't leave the microwave open."
subgoals:
  - [Open, Microwave]
  - [Pick, Potato]
  - [Put, Potato, CounterTop]
  - [Close, Microwave]
targets: {Potato: potato_1, Microwave: microwave_1, CounterTop: countertop_2}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: potato_1
    actions: [[GoToObject, potato_1], [PickupObject, potato_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: potato_1, "on": countertop_2}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Potato]
  - [[GoToObject, potato_1], [PickupObject, potato_1]]
  # [Put, Potato, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 48
notes: "Take out of a closed receptacle, close it (Open Microwave; Pick Potato; Put Potato CounterTop; Close Microwave); after sub-goal 1 the human moves potato_1 from microwave_1 to sink_1."
