include: [_common.yaml]
id: kitchen_1_t3
ego: {position: [1.0, 2.75], heading_deg: 270}
human: {position: [3.25, 0.75], heading_deg: 270}
instructions:
  clear: "Open the cabinet, then pick up the salt shaker and put it in the cabinet. Leave the cabinet open."
  medium: "Could you open the cabinet and put the salt shaker inside? You can leave it open."
  vague: "I'd like the salt in the cabinet, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, SaltShaker]
  - [Put, SaltShaker, Cabinet]
targets: {Cabinet: cabinet_1, SaltShaker: saltshaker_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: saltshaker_1
    actions: [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1], [GoToObject, countertop_2],
              [PutObject, countertop_2]]
    seen_in_expert_run: true
goal:
  - {object: saltshaker_1, in: cabinet_1}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, SaltShaker]
  - [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 23
notes: "Open and put in (Open Cabinet; Pick SaltShaker; Put SaltShaker Cabinet); after sub-goal 1 the human moves saltshaker_1 from diningtable_1 to countertop_2."
