include: [_common.yaml]
id: kitchen_2_v3_t4
ego: {position: [2.25, 1.25], heading_deg: 0}
human: {position: [5.0, 2.5], heading_deg: 0}
instructions:
  clear: "Open the cabinet next to the stove burner, pick up the butter knife, and put it in the cabinet; leave the cabinet open."
  medium: "Please put the butter knife in the cabinet next to the stove and leave the cabinet open."
  vague: "I'd like the little knife for butter in the cabinet next to the stove, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Cabinet]
targets: {Cabinet: cabinet_1, ButterKnife: butterknife_1}
external_agent:
  - trigger: {at_step: 10}
    kind: moved_receptacle
    object: butterknife_1
    actions: [[GoToObject, plate_2], [PickupObject, plate_2], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: butterknife_1, in: Cabinet}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1], [GoToObject, butterknife_1],
     [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 36
notes: "Open and put in (Open Cabinet; Pick ButterKnife; Put ButterKnife Cabinet); at ego step 10 the human carries plate_2 (with butterknife_1) from diningtable_1 to countertop_1."
