include: [_common.yaml]
id: house_4r_2_v5_t3
ego: {position: [5.25, 4.25], heading_deg: 90}
human: {position: [2.75, 6.5], heading_deg: 90}
instructions:
  clear: "Open the cabinet next to the microwave in the kitchen, pick up the pepper shaker, put it in the drawer next to the dining table in the kitchen, and then close the cabinet."
  medium: "Could you get the pepper shaker out of the cabinet next to the microwave in the kitchen, put it in the drawer next to the dining table in the kitchen, and shut the cabinet again?"
  vague: "I need the pepper out of the cabinet next to the microwave in the kitchen and in the drawer next to the dining table in the kitchen. Please shut the cabinet when you're done."
subgoals:
  - [Open, Cabinet]
  - [Pick, PepperShaker]
  - [Put, PepperShaker, Drawer]
  - [Close, Cabinet]
targets: {PepperShaker: peppershaker_1, Cabinet: cabinet_2, Drawer: drawer_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: peppershaker_1
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, peppershaker_1],
              [PickupObject, peppershaker_1], [GoToObject, cabinet_2], [CloseObject, cabinet_2],
              [GoToObject, dresser_2], [PutObject, dresser_2]]
    seen_in_expert_run: false
goal:
  - {object: peppershaker_1, in: Drawer}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, PepperShaker]
  - [[GoToObject, peppershaker_1], [PickupObject, peppershaker_1]]
  # [Put, PepperShaker, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 103
notes: "Take out of a closed receptacle, close it (Open Cabinet; Pick PepperShaker; Put PepperShaker Drawer; Close Cabinet); before the ego starts the human carries peppershaker_1 from cabinet_2 in the kitchen to dresser_2 in the bedroom."
