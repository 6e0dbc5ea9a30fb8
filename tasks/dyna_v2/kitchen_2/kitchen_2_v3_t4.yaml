include: [_common.yaml]
id: kitchen_2_v3_t4
ego: {position: [2.25, 2.5], heading_deg: 180}
human: {position: [5.5, 2.5], heading_deg: 270}
instructions:
  clear: "Open the cabinet next to the stove burner, pick up the butter knife, put it in the cabinet, and close the cabinet."
  medium: "Can you put the butter knife away in the cabinet next to the stove and close it afterwards?"
  vague: "The little knife for butter should be kept in the cabinet next to the stove burner, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, ButterKnife: butterknife_1}
external_agent:
  - trigger: {at_step: 13}
    kind: moved_receptacle
    object: butterknife_1
    actions: [[GoToObject, plate_2], [PickupObject, plate_2], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: butterknife_1, in: Cabinet}
  - {object: cabinet_1, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1], [GoToObject, butterknife_1],
     [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_1], [CloseObject, cabinet_1]]
expert_steps: 42
notes: "Open, put in, close (Open Cabinet; Pick ButterKnife; Put ButterKnife Cabinet; Close Cabinet); at ego step 13 the human carries plate_2 (with butterknife_1) from diningtable_1 to shelf_1."
