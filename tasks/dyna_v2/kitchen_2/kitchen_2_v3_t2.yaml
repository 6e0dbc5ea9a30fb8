include: [_common.yaml]
id: kitchen_2_v3_t2
ego: {position: [1.75, 1.75], heading_deg: 90}
human: {position: [5.0, 2.75], heading_deg: 270}
instructions:
  clear: "First pick up the bread and place it in the pot. Next, pick up the salt shaker and place it in the sink."
  medium: "I need the bread in the pot and the salt shaker in the sink, please."
  vague: "Let's tidy up: the loaf goes in the pot, and the salt belongs in the sink."
subgoals:
  - [Pick, Bread]
  - [Put, Bread, Pot]
  - [Pick, SaltShaker]
  - [Put, SaltShaker, Sink]
targets: {Bread: bread_1, Pot: pot_1, SaltShaker: saltshaker_1, Sink: sink_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: bread_1
    actions: [[GoToObject, bread_1], [PickupObject, bread_1], [GoToObject, microwave_1], [OpenObject, microwave_1],
              [PutObject, microwave_1], [CloseObject, microwave_1]]
    seen_in_expert_run: true
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: saltshaker_1
    actions: [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: bread_1, in: pot_1}
  - {object: saltshaker_1, in: sink_1}
expert:  # one block per sub-goal
  # [Pick, Bread]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, Pot]
  - [[GoToObject, pot_1], [PutObject, pot_1]]
  # [Pick, SaltShaker]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
expert_steps: 41
notes: "Two placements (Pick Bread; Put Bread Pot; Pick SaltShaker; Put SaltShaker Sink); before the ego starts the human shifts bread_1 a short way, from countertop_1 to microwave_1; after sub-goal 2 the human shifts saltshaker_1 a short way, from countertop_2 to cabinet_1."
