include: [_common.yaml]
id: house_8r_2_v4_t3
ego: {position: [4.0, 1.0], heading_deg: 180}
human: {position: [2.5, 8.0], heading_deg: 0}
instructions:
  clear: "Open the refrigerator. Then pick up the kettle and put it inside the refrigerator. Finally, close the refrigerator."
  medium: "Can you put the kettle away in the fridge and close it afterwards?"
  vague: "The thing I boil water in should be kept in the refrigerator, and please don't leave the refrigerator open."
subgoals:
  - [Open, Fridge]
  - [Pick, Kettle]
  - [Put, Kettle, Fridge]
  - [Close, Fridge]
targets: {Fridge: fridge_1, Kettle: kettle_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, shelf_3], [PutObject, shelf_3]]
    seen_in_expert_run: false
goal:
  - {object: kettle_1, in: fridge_1}
  - {object: fridge_1, open: false}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Fridge]
  - [[GoToObject, fridge_1], [PutObject, fridge_1]]
  # [Close, Fridge]
  - [[GoToObject, fridge_1], [CloseObject, fridge_1]]
expert_steps: 151
notes: "Open, put in, close (Open Fridge; Pick Kettle; Put Kettle Fridge; Close Fridge); before the ego starts the human carries kettle_1 from countertop_1 in the kitchen to shelf_3 in the bedroom."
