include: [_common.yaml]
id: kitchen_3_v3_t5
ego: {position: [2.5, 1.75], heading_deg: 0}
human: {position: [0.5, 1.0], heading_deg: 0}
instructions:
  clear: "Open the drawer and pick up the knife. Put it in the cup, then close the drawer."
  medium: "Please take the knife from the drawer to the cup, and close the drawer behind you."
  vague: "I need the sharp knife out of the drawer and in the cup. Please shut the drawer when you're done."
subgoals:
  - [Open, Drawer]
  - [Pick, Knife]
  - [Put, Knife, Cup]
  - [Close, Drawer]
targets: {Knife: knife_1, Drawer: drawer_1, Cup: cup_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: knife_1
    actions: [[GoToObject, knife_1], [PickupObject, knife_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: knife_1, in: cup_1}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, Knife]
  - [[GoToObject, knife_1], [PickupObject, knife_1]]
  # [Put, Knife, Cup]
  - [[GoToObject, cup_1], [PutObject, cup_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 47
notes: "Take out of a closed receptacle, close it (Open Drawer; Pick Knife; Put Knife Cup; Close Drawer); after sub-goal 1 the human moves knife_1 from drawer_1 to sink_1."
