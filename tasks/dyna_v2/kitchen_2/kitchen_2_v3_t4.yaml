include: [_common.yaml]
id: kitchen_2_v3_t4
ego: {position: [2.0, 2.5], heading_deg: 180}
human: {position: [5.25, 2.75], heading_deg: 0}
instructions:
  clear: "Pick up the mug and put it in the cabinet next to the stove burner, then pick up the butter knife and put it on the counter top next to the coffee machine."
  medium: "Please move the mug to the cabinet next to the stove burner, and after that the butter knife to the counter next to the coffee maker."
  vague: "Before I sit down, I'd like my coffee mug in the cabinet next to the stove burner and the little knife for butter on the counter next to the coffee maker."
subgoals:
  - [Pick, Mug]
  - [Put, Mug, Cabinet]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, CounterTop]
targets: {Mug: mug_1, Cabinet: cabinet_1, ButterKnife: butterknife_1, CounterTop: countertop_2}
external_agent:
  - trigger: {at_step: 10}
    kind: moved_receptacle
    object: butterknife_1
    actions: [[GoToObject, plate_2], [PickupObject, plate_2], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: mug_1, in: Cabinet}
  - {object: butterknife_1, "on": CounterTop}
expert:  # one block per sub-goal
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
expert_steps: 37
notes: "Two placements (Pick Mug; Put Mug Cabinet; Pick ButterKnife; Put ButterKnife CounterTop); at ego step 10 the human carries plate_2 (with butterknife_1) from diningtable_1 to shelf_1."
