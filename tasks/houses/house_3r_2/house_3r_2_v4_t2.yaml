include: [_common.yaml]
id: house_3r_2_v4_t2
ego: {position: [0.5, 4.0], heading_deg: 270}
human: {position: [1.75, 8.5], heading_deg: 270}
instructions:
  clear: "Open the drawer next to the bed in the bedroom, then pick up the cloth and put it in the drawer. Leave the drawer open."
  medium: "Could you open the drawer next to the bed in the bedroom and put the cloth inside? You can leave it open."
  vague: "I'd like the cleaning rag in the drawer next to the bed in the bedroom, and leave it open so I can check on it."
subgoals:
  - [Open, Drawer]
  - [Pick, Cloth]
  - [Put, Cloth, Drawer]
targets: {Drawer: drawer_2, Cloth: cloth_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: cloth_1
    actions: [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1],
              [PickupObject, cloth_1], [GoToObject, laundryhamper_1], [CloseObject, laundryhamper_1],
              [GoToObject, shelf_3], [PutObject, shelf_3]]
    seen_in_expert_run: true
goal:
  - {object: cloth_1, in: Drawer}
  - {object: drawer_2, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_2], [OpenObject, drawer_2]]
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Drawer]
  - [[GoToObject, drawer_2], [PutObject, drawer_2]]
expert_steps: 82
notes: "Open and put in (Open Drawer; Pick Cloth; Put Cloth Drawer); after sub-goal 1 the human shifts cloth_1 a short way, from laundryhamper_1 to shelf_3."
