include: [_common.yaml]
id: house_8r_1_v5_t3
ego: {position: [4.75, 2.0], heading_deg: 180}
human: {position: [2.25, 7.25], heading_deg: 180}
instructions:
  clear: "Open the drawer next to the refrigerator in the kitchen, pick up the pepper shaker, put it in the drawer, and close the drawer."
  medium: "Can you put the pepper shaker away in the drawer next to the refrigerator in the kitchen and close it afterwards?"
  vague: "The pepper should be kept in the drawer next to the refrigerator in the kitchen, and please don't leave the drawer open."
subgoals:
  - [Open, Drawer]
  - [Pick, PepperShaker]
  - [Put, PepperShaker, Drawer]
  - [Close, Drawer]
targets: {Drawer: drawer_1, PepperShaker: peppershaker_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: peppershaker_1
    actions: [[GoToObject, peppershaker_1], [PickupObject, peppershaker_1], [GoToObject, shelf_6],
              [PutObject, shelf_6]]
    seen_in_expert_run: false
goal:
  - {object: peppershaker_1, in: Drawer}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, PepperShaker]
  - [[GoToObject, peppershaker_1], [PickupObject, peppershaker_1]]
  # [Put, PepperShaker, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 189
notes: "Open, put in, close (Open Drawer; Pick PepperShaker; Put PepperShaker Drawer; Close Drawer); before the ego starts the human carries peppershaker_1 from sink_1 in the kitchen to shelf_6 in the bathroom."
