include: [_common.yaml]
id: bedroom_3_v3_t5
ego: {position: [2.5, 2.0], heading_deg: 180}
human: {position: [3.75, 3.5], heading_deg: 270}
instructions:
  clear: "Open the laundry hamper and pick up the cloth. Put it on the shelf, then close the laundry hamper."
  medium: "Please take the cloth from the laundry basket to the shelf, and close the laundry basket behind you."
  vague: "I need the cleaning rag out of the laundry basket and on the shelf. Please shut the laundry basket when you're done."
subgoals:
  - [Open, LaundryHamper]
  - [Pick, Cloth]
  - [Put, Cloth, Shelf]
  - [Close, LaundryHamper]
targets: {Cloth: cloth_1, LaundryHamper: laundryhamper_1, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: cloth_1
    actions: [[GoToObject, cloth_1], [PickupObject, cloth_1], [GoToObject, dresser_1], [PutObject, dresser_1]]
    seen_in_expert_run: true
goal:
  - {object: cloth_1, "on": shelf_1}
  - {object: laundryhamper_1, open: false}
expert:  # one block per sub-goal
  # [Open, LaundryHamper]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1]]
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Close, LaundryHamper]
  - [[GoToObject, laundryhamper_1], [CloseObject, laundryhamper_1]]
expert_steps: 41
notes: "Take out of a closed receptacle, close it (Open LaundryHamper; Pick Cloth; Put Cloth Shelf; Close LaundryHamper); after sub-goal 1 the human moves cloth_1 from laundryhamper_1 to dresser_1."
