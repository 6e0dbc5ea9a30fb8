include: [_common.yaml]
id: house_6r_1_v5_t4
ego: {position: [4.5, 1.5], heading_deg: 180}
human: {position: [1.75, 7.5], heading_deg: 0}
instructions:
  clear: "Open the drawer next to the refrigerator in the kitchen, then pick up the spoon and put it in the drawer. Leave the drawer open."
  medium: "Could you open the drawer next to the fridge in the kitchen and put the spoon inside? You can leave it open."
  vague: "The spoon I stir my tea with needs to go in the drawer next to the refrigerator in the kitchen; just leave the drawer open afterwards."
subgoals:
  - [Open, Drawer]
  - [Pick, Spoon]
  - [Put, Spoon, Drawer]
targets: {Drawer: drawer_1, Spoon: spoon_1}
external_agent:
  - trigger: {at_step: 10}
    kind: other_carrier
    object: spoon_1
    actions: [[GoToObject, spoon_1], [PickupObject, spoon_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: spoon_1, in: Drawer}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Spoon]
  - [[GoToObject, spoon_1], [PickupObject, spoon_1]]
  # [Put, Spoon, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 53
notes: "Open and put in (Open Drawer; Pick Spoon; Put Spoon Drawer); at ego step 10 the human moves spoon_1 from countertop_2 to sink_1."
