include: [_common.yaml]
id: gen_kitchen_1_t2
ego: {position: [5.0, 2.25], heading_deg: 90}
human: {position: [1.25, 2.75], heading_deg: 0}
instructions:
  clear: "Open the drawer, pick up the knife, and put it in the drawer; leave the drawer open."
  medium: "Could you open the drawer and put the knife inside? You can leave it open."
  vague: "The sharp knife needs to go in the drawer; just leave the drawer open afterwards."
subgoals:
  - [Open, Drawer]
  - [Pick, Knife]
  - [Put, Knife, Drawer]
targets: {Drawer: drawer_1, Knife: knife_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: knife_1
    actions: [[GoToObject, knife_1], [PickupObject, knife_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: knife_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Knife]
  - [[GoToObject, knife_1], [PickupObject, knife_1]]
  # [Put, Knife, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 40
notes: "Open and put in (Open Drawer; Pick Knife; Put Knife Drawer); after sub-goal 1 the human moves knife_1 from countertop_1 to sink_1."
