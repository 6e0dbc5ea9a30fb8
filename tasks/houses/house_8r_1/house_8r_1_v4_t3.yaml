include: [_common.yaml]
id: house_8r_1_v4_t3
ego: {position: [4.25, 3.0], heading_deg: 180}
human: {position: [2.5, 6.5], heading_deg: 0}
instructions:
  clear: "Open the refrigerator, pick up the lettuce, put it on the plate, and then close the refrigerator."
  medium: "Please take the lettuce from the refrigerator to the plate, and close the refrigerator behind you."
  vague: "I need the head of salad out of the fridge and on the plate. Please shut the refrigerator when you're done."
subgoals:
  - [Open, Fridge]
  - [Pick, Lettuce]
  - [Put, Lettuce, Plate]
  - [Close, Fridge]
targets: {Lettuce: lettuce_1, Fridge: fridge_1, Plate: plate_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: lettuce_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, lettuce_1], [PickupObject, lettuce_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_8], [PutObject, shelf_8]]
    seen_in_expert_run: true
goal:
  - {object: lettuce_1, "on": plate_1}
  - {object: fridge_1, open: false}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Lettuce]
  - [[GoToObject, lettuce_1], [PickupObject, lettuce_1]]
  # [Put, Lettuce, Plate]
  - [[GoToObject, plate_1], [PutObject, plate_1]]
  # [Close, Fridge]
  - [[GoToObject, fridge_1], [CloseObject, fridge_1]]
expert_steps: 218
notes: "Take out of a closed receptacle, close it (Open Fridge; Pick Lettuce; Put Lettuce Plate; Close Fridge); before the ego starts the human carries lettuce_1 from fridge_1 in the kitchen to shelf_8 in the bedroom."
