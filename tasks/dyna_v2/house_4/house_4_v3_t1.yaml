include: [_common.yaml]
id: house_4_v3_t1
ego: {position: [2.5, 3.25], heading_deg: 90}
human: {position: [7.25, 1.75], heading_deg: 0}
instructions:
  clear: "Open the drawer in the bathroom, pick up the cloth in the bathroom, put it in the cabinet, and then close the drawer."
  medium: "Please take the cloth in the bathroom from the drawer in the bathroom to the cabinet, and close the drawer behind you."
  vague: "I need the cleaning rag in the bathroom out of the drawer in the bathroom and in the cabinet. Please shut the drawer when you're done."
subgoals:
  - [Open, Drawer]
  - [Pick, Cloth]
  - [Put, Cloth, Cabinet]
  - [Close, Drawer]
targets: {Cloth: cloth_2, Drawer: drawer_2, Cabinet: cabinet_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: cloth_2
    actions: [[GoToObject, drawer_2], [OpenObject, drawer_2], [GoToObject, cloth_2], [PickupObject, cloth_2],
              [GoToObject, drawer_2], [CloseObject, drawer_2], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: false
goal:
  - {object: cloth_2, in: cabinet_1}
  - {object: drawer_2, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_2], [OpenObject, drawer_2]]
  # [Pick, Cloth]
  - [[GoToObject, cloth_2], [PickupObject, cloth_2]]
  # [Put, Cloth, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_2], [CloseObject, drawer_2]]
expert_steps: 222
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick Cloth; Put Cloth Cabinet; Close Drawer); before the ego starts the human carries cloth_2 from drawer_2 in the bathroom to shelf_2 in the bedroom."
