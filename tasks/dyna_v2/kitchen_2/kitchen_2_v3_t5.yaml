include: [_common.yaml]
id: kitchen_2_v3_t5
ego: {position: [1.25, 1.75], heading_deg: 180}
human: {position: [4.5, 2.5], heading_deg: 270}
instructions:
  clear: "Pick up the spatula and put it in the mug, then pick up the mug and put it in the cabinet next to the stove burner."
  medium: "Could you drop the spatula in the mug and carry the mug over to the cabinet next to the stove burner?"
  vague: "The pancake flipper should be kept in the mug, and the mug itself belongs in the cabinet next to the stove."
subgoals:
  - [Pick, Spatula]
  - [Put, Spatula, Mug]
  - [Pick, Mug]
  - [Put, Mug, Cabinet]
targets: {Mug: mug_1, Spatula: spatula_1, Cabinet: cabinet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: mug_1
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: spatula_1, in: mug_1}
  - {object: mug_1, in: Cabinet}
expert:  # one block per sub-goal
  # [Pick, Spatula]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, spatula_1], [PickupObject, spatula_1]]
  # [Put, Spatula, Mug]
  - [[GoToObject, mug_1], [PutObject, mug_1]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 36
notes: "Nest into a movable receptacle and carry it (Pick Spatula; Put Spatula Mug; Pick Mug; Put Mug Cabinet); after sub-goal 1 the human moves mug_1 from coffeemachine_1 to countertop_1."
