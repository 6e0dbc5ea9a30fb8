include: [_common.yaml]
id: house_2r_0_v5_t3
ego: {position: [0.75, 2.25], heading_deg: 0}
human: {position: [10.25, 2.25], heading_deg: 180}
instructions:
  clear: "Pick up the pepper shaker and put it in the cabinet next to the dresser in the living room, then pick up the box and put it on the side table next to the TV stand in the living room."
  medium: "Could you put the pepper shaker in the cabinet next to the dresser in the living room and the box on the side table next to the TV stand in the living room?"
  vague: "Before I sit down, I'd like the pepper in the cabinet next to the dresser in the living room and the little storage box on the side table next to the TV stand in the living room."
subgoals:
  - [Pick, PepperShaker]
  - [Put, PepperShaker, Cabinet]
  - [Pick, Box]
  - [Put, Box, SideTable]
targets: {PepperShaker: peppershaker_1, Cabinet: cabinet_1, Box: box_1, SideTable: sidetable_2}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: peppershaker_1
    actions: [[GoToObject, peppershaker_1], [PickupObject, peppershaker_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: peppershaker_1, in: Cabinet}
  - {object: box_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, PepperShaker]
  - [[GoToObject, peppershaker_1], [PickupObject, peppershaker_1]]
  # [Put, PepperShaker, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
expert_steps: 64
notes: "Two placements (Pick PepperShaker; Put PepperShaker Cabinet; Pick Box; Put Box SideTable); before the ego starts the human carries peppershaker_1 from countertop_3 in the kitchen to sidetable_2 in the living room."
