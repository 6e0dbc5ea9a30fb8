include: [_common.yaml]
id: gen_kitchen_2_t4
ego: {position: [4.25, 2.5], heading_deg: 270}
human: {position: [1.75, 1.0], heading_deg: 0}
instructions:
  clear: "Open the cabinet, pick up the spatula, and put it in the cabinet; leave the cabinet open."
  medium: "Could you open the cabinet and put the spatula inside? You can leave it open."
  vague: "The pancake flipper needs to go in the cabinet; just leave the cabinet open afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, Spatula]
  - [Put, Spatula, Cabinet]
targets: {Cabinet: cabinet_1, Spatula: spatula_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: spatula_1
    actions: [[GoToObject, spatula_1], [PickupObject, spatula_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: spatula_1, in: cabinet_1}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Spatula]
  - [[GoToObject, spatula_1], [PickupObject, spatula_1]]
  # [Put, Spatula, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 20
notes: "Open and put in (Open Cabinet; Pick Spatula; Put Spatula Cabinet); after sub-goal 1 the human moves spatula_1 from sink_1 to countertop_1."
