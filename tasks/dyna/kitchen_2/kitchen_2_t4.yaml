include: [_common.yaml]
id: kitchen_2_t4
ego: {position: [2.5, 2.0], heading_deg: 90}
human: {position: [4.75, 2.5], heading_deg: 180}
instructions:
  clear: "First pick up the kettle and place it in the cabinet next to the sink. Next, pick up the pot and place it on the dining table."
  medium: "Please move the kettle to the cabinet next to the sink, and after that the pot to the dining table."
  vague: "Things are all over the place in the kitchen. The thing I boil water in should be in the cabinet next to the sink, and I'd like the soup pot on the dining table too."
subgoals:
  - [Pick, Kettle]
  - [Put, Kettle, Cabinet]
  - [Pick, Pot]
  - [Put, Pot, DiningTable]
targets: {Kettle: kettle_1, Cabinet: cabinet_2, Pot: pot_1, DiningTable: diningtable_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: kettle_1, in: cabinet_2}
  - {object: pot_1, "on": diningtable_1}
expert:  # one block per sub-goal
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [PutObject, cabinet_2]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
expert_steps: 29
notes: "Two placements (Pick Kettle; Put Kettle Cabinet; Pick Pot; Put Pot DiningTable); after sub-goal 2 the human shifts pot_1 to another spot on shelf_1."
