include: [_common.yaml]
id: house_2r_0_v4_t2
ego: {position: [0.25, 0.75], heading_deg: 0}
human: {position: [11.5, 2.25], heading_deg: 270}
instructions:
  clear: "Pick up the spatula and put it in the cup, then pick up the cup and put it on the dining table."
  medium: "Could you drop the spatula in the cup and carry the cup over to the dining table?"
  vague: "I'm done with the pancake flipper for now. Keep it in the cup, and I'd like the cup on the dining table."
subgoals:
  - [Pick, Spatula]
  - [Put, Spatula, Cup]
  - [Pick, Cup]
  - [Put, Cup, DiningTable]
targets: {Cup: cup_1, Spatula: spatula_1, DiningTable: diningtable_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: cup_1
    actions: [[GoToObject, cup_1], [PickupObject, cup_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: true
goal:
  - {object: spatula_1, in: cup_1}
  - {object: cup_1, "on": diningtable_1}
expert:  # one block per sub-goal
  # [Pick, Spatula]
  - [[GoToObject, spatula_1], [PickupObject, spatula_1]]
  # [Put, Spatula, Cup]
  - [[GoToObject, cup_1], [PutObject, cup_1]]
  # [Pick, Cup]
  - [[GoToObject, cup_1], [PickupObject, cup_1]]
  # [Put, Cup, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
expert_steps: 71
notes: "Nest into a movable receptacle and carry it (Pick Spatula; Put Spatula Cup; Pick Cup; Put Cup DiningTable); after sub-goal 1 the human shifts cup_1 a short way, from coffeemachine_1 to countertop_2."
