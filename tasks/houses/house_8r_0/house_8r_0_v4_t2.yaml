include: [_common.yaml]
id: house_8r_0_v4_t2
ego: {position: [1.0, 2.0], heading_deg: 270}
human: {position: [4.25, 6.75], heading_deg: 180}
instructions:
  clear: "Open the cabinet next to the coffee machine in the kitchen, pick up the salt shaker, put it in the cabinet, and close the cabinet."
  medium: "Please store the salt shaker in the cabinet next to the coffee maker in the kitchen; you'll have to open it first, and shut it when you're done."
  vague: "The salt should be kept in the cabinet next to the coffee machine in the kitchen, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, SaltShaker]
  - [Put, SaltShaker, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_2, SaltShaker: saltshaker_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: saltshaker_1
    actions: [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1], [GoToObject, drawer_1],
              [OpenObject, drawer_1], [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: saltshaker_1, in: Cabinet}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, SaltShaker]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 56
notes: "Open, put in, close (Open Cabinet; Pick SaltShaker; Put SaltShaker Cabinet; Close Cabinet); after sub-goal 1 the human shifts saltshaker_1 a short way, from countertop_1 to drawer_1."
