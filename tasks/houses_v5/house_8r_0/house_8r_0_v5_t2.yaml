include: [_common.yaml]
id: house_8r_0_v5_t2
ego: {position: [1.5, 2.5], heading_deg: 180}
human: {position: [4.5, 6.75], heading_deg: 90}
instructions:
  clear: "Open the cabinet next to the coffee machine in the kitchen. Then pick up the salt shaker and put it inside the cabinet. Finally, close the cabinet."
  medium: "Please store the salt shaker in the cabinet next to the coffee maker in the kitchen; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put the salt away in the cabinet next to the coffee machine in the kitchen; make sure it's shut afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, SaltShaker]
  - [Put, SaltShaker, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_2, SaltShaker: saltshaker_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: saltshaker_1
    actions: [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: saltshaker_1, in: Cabinet}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, SaltShaker]
  - [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 65
notes: "Open, put in, close (Open Cabinet; Pick SaltShaker; Put SaltShaker Cabinet; Close Cabinet); after sub-goal 1 the human moves saltshaker_1 from countertop_1 to sink_1."
