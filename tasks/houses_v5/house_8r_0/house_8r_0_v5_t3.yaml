include: [_common.yaml]
id: house_8r_0_v5_t3
ego: {position: [1.5, 1.25], heading_deg: 180}
human: {position: [3.75, 7.0], heading_deg: 90}
instructions:
  clear: "Open the cabinet next to the coffee machine in the kitchen, pick up the kettle, and put it in the cabinet; leave the cabinet open."
  medium: "Could you open the cabinet next to the coffee maker in the kitchen and put the kettle inside? You can leave it open."
  vague: "The thing I boil water in needs to go in the cabinet next to the coffee maker in the kitchen; just leave the cabinet open afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, Kettle]
  - [Put, Kettle, Cabinet]
targets: {Cabinet: cabinet_2, Kettle: kettle_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: kettle_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, kettle_1], [PickupObject, kettle_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_5], [PutObject, shelf_5]]
    seen_in_expert_run: false
goal:
  - {object: kettle_1, in: Cabinet}
  - {object: cabinet_2, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
expert_steps: 161
notes: "Open and put in (Open Cabinet; Pick Kettle; Put Kettle Cabinet); before the ego starts the human carries kettle_1 from fridge_1 in the kitchen to shelf_5 in the bathroom."
