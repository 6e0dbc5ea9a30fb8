include: [_common.yaml]
id: bedroom_3_t3
ego: {position: [3.0, 2.25], heading_deg: 270}
human: {position: [5.0, 3.5], heading_deg: 180}
instructions:
  clear: "Open the drawer, then pick up the pen and put it in the drawer. Leave the drawer open."
  medium: "Could you open the drawer and put my pen inside? You can leave it open."
  vague: "The thing I write with needs to go in the drawer; just leave the drawer open afterwards."
subgoals:
  - [Open, Drawer]
  - [Pick, Pen]
  - [Put, Pen, Drawer]
targets: {Drawer: drawer_1, Pen: pen_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: pen_1
    actions: [[GoToObject, pen_1], [PickupObject, pen_1], [GoToObject, chair_1], [PutObject, chair_1]]
    seen_in_expert_run: false
goal:
  - {object: pen_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Pen]
  - [[GoToObject, pen_1], [PickupObject, pen_1]]
  # [Put, Pen, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 22
notes: "Open and put in (Open Drawer; Pick Pen; Put Pen Drawer); before the ego starts the human shifts pen_1 a short way, from desk_1 to chair_1."
