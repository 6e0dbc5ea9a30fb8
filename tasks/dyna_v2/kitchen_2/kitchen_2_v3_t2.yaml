include: [_common.yaml]
id: kitchen_2_v3_t2
ego: {position: [2.0, 2.5], heading_deg: 90}
human: {position: [5.0, 2.5], heading_deg: 180}
instructions:
  clear: "First pick up the butter knife and place it in the pan. Next, pick up the salt shaker and place it on the dining table."
  medium: "Could you put the butter knife in the pan and the salt shaker on the dining table?"
  vague: "Things are all over the place in the kitchen. The little knife for butter should be in the pan, and I'd like the salt on the dining table too."
subgoals:
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Pan]
  - [Pick, SaltShaker]
  - [Put, SaltShaker, DiningTable]
targets: {ButterKnife: butterknife_1, Pan: pan_1, SaltShaker: saltshaker_1, DiningTable: diningtable_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: saltshaker_1
    actions: [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: butterknife_1, in: pan_1}
  - {object: saltshaker_1, "on": diningtable_1}
expert:  # one block per sub-goal
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Pick, SaltShaker]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
expert_steps: 48
notes: "Two placements (Pick ButterKnife; Put ButterKnife Pan; Pick SaltShaker; Put SaltShaker DiningTable); after sub-goal 1 the human shifts saltshaker_1 a short way, from countertop_2 to cabinet_1."
