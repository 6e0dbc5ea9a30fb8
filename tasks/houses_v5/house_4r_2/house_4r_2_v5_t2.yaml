include: [_common.yaml]
id: house_4r_2_v5_t2
ego: {position: [4.75, 3.75], heading_deg: 0}
human: {position: [3.75, 6.25], heading_deg: 0}
instructions:
  clear: "Open the microwave and pick up the bread. Put it on the counter top next to the refrigerator in the kitchen, then close the microwave."
  medium: "Please take the bread from the microwave to the counter top next to the fridge in the kitchen, and close the microwave behind you."
  vague: "I don't want the loaf in the microwave any more; it should be on the counter top next to the refrigerator in the kitchen. And don't leave the microwave open."
subgoals:
  - [Open, Microwave]
  - [Pick, Bread]
  - [Put, Bread, CounterTop]
  - [Close, Microwave]
targets: {Bread: bread_1, Microwave: microwave_1, CounterTop: countertop_3}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: bread_1
    actions: [[GoToObject, bread_1], [PickupObject, bread_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: bread_1, "on": CounterTop}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Bread]
  - [[GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, CounterTop]
  - [[GoToObject, countertop_3], [PutObject, countertop_3]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 57
notes: "Take out of a closed receptacle, close it (Open Microwave; Pick Bread; Put Bread CounterTop; Close Microwave); after sub-goal 1 the human moves bread_1 from microwave_1 to sink_1."
