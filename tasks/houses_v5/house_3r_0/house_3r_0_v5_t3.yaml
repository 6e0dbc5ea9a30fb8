include: [_common.yaml]
id: house_3r_0_v5_t3
ego: {position: [1.5, 0.75], heading_deg: 270}
human: {position: [3.25, 10.5], heading_deg: 180}
instructions:
  clear: "Pick up the spatula and place it in the mug. Then pick up the mug and set it on the side table next to the sofa in the living room."
  medium: "Please put the spatula in the mug, and then move the mug to the side table next to the couch in the living room."
  vague: "The pancake flipper should be kept in the mug, and the mug itself belongs on the side table next to the couch in the living room."
subgoals:
  - [Pick, Spatula]
  - [Put, Spatula, Mug]
  - [Pick, Mug]
  - [Put, Mug, SideTable]
targets: {Mug: mug_1, Spatula: spatula_1, SideTable: sidetable_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: spatula_1
    actions: [[GoToObject, spatula_1], [PickupObject, spatula_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: false
goal:
  - {object: spatula_1, in: mug_1}
  - {object: mug_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, Spatula]
  - [[GoToObject, spatula_1], [PickupObject, spatula_1]]
  # [Put, Spatula, Mug]
  - [[GoToObject, mug_1], [PutObject, mug_1]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
expert_steps: 89
notes: "Nest into a movable receptacle and carry it (Pick Spatula; Put Spatula Mug; Pick Mug; Put Mug SideTable); before the ego starts the human carries spatula_1 from countertop_2 in the kitchen to sidetable_2 in the living room."
