include: [_common.yaml]
id: kitchen_3_t4
ego: {position: [2.25, 1.5], heading_deg: 270}
human: {position: [1.75, 1.0], heading_deg: 0}
instructions:
  clear: "Take the salt shaker and put it on the counter top next to the microwave."
  medium: "The salt shaker belongs on the counter top next to the microwave; could you take care of that?"
  vague: "I left the salt somewhere in the kitchen; please help me find it and leave it on the counter top next to the microwave."
subgoals:
  - [Pick, SaltShaker]
  - [Put, SaltShaker, CounterTop]
targets: {SaltShaker: saltshaker_1, CounterTop: countertop_2}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: saltshaker_1
    actions: [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1], [GoToObject, diningtable_1],
              [PutObject, diningtable_1]]
    seen_in_expert_run: true
goal:
  - {object: saltshaker_1, "on": countertop_2}
expert:  # one block per sub-goal
  # [Pick, SaltShaker]
  - [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
expert_steps: 21
notes: "Pick and place (Pick SaltShaker; Put SaltShaker CounterTop); before the ego starts the human shifts saltshaker_1 to another spot on diningtable_1."
