include: [_common.yaml]
id: bathroom_4_v3_t5
ego: {position: [4.25, 1.0], heading_deg: 0}
human: {position: [1.25, 3.5], heading_deg: 90}
instructions:
  clear: "Open the drawer, pick up the toilet paper from the shelf, and put it in the drawer; leave the drawer open."
  medium: "Please put the toilet paper from the shelf in the drawer and leave the drawer open."
  vague: "I'd like the spare roll from the shelf in the drawer, and leave it open so I can check on it."
subgoals:
  - [Open, Drawer]
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, Drawer]
targets: {Drawer: drawer_1, ToiletPaper: toiletpaper_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: toiletpaper_1
    actions: [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: true
goal:
  - {object: toiletpaper_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, ToiletPaper]
  - [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1]]
  # [Put, ToiletPaper, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 36
notes: "Open and put in (Open Drawer; Pick ToiletPaper; Put ToiletPaper Drawer); after sub-goal 1 the human moves toiletpaper_1 from shelf_1 to bathtub_1."
