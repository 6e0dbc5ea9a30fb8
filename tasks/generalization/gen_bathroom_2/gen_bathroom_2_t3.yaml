include: [_common.yaml]
id: gen_bathroom_2_t3
ego: {position: [2.25, 1.25], heading_deg: 0}
human: {position: [1.0, 1.5], heading_deg: 90}
instructions:
  clear: "Open the drawer, pick up the cloth, and put it in the drawer; leave the drawer open."
  medium: "Could you open the drawer and put the cloth inside? You can leave it open."
  vague: "I'd like the cleaning rag in the drawer, and leave it open so I can check on it."
subgoals:
  - [Open, Drawer]
  - [Pick, Cloth]
  - [Put, Cloth, Drawer]
targets: {Drawer: drawer_1, Cloth: cloth_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: cloth_1
    actions: [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1],
              [PickupObject, cloth_1], [GoToObject, laundryhamper_1], [CloseObject, laundryhamper_1],
              [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: cloth_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 16
notes: "Open and put in (Open Drawer; Pick Cloth; Put Cloth Drawer); after sub-goal 1 the human moves cloth_1 from laundryhamper_1 to countertop_1."
