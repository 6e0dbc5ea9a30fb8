include: [_common.yaml]
id: house_3r_0_v4_t2
ego: {position: [1.25, 0.75], heading_deg: 90}
human: {position: [3.5, 10.75], heading_deg: 0}
instructions:
  clear: "Pick up the spatula and put it in the mug, then pick up the mug and put it on the TV stand."
  medium: "Could you drop the spatula in the mug and carry the mug over to the TV stand?"
  vague: "I'm done with the pancake flipper for now. Keep it in the mug, and I'd like the mug on the TV stand."
subgoals:
  - [Pick, Spatula]
  - [Put, Spatula, Mug]
  - [Pick, Mug]
  - [Put, Mug, TVStand]
targets: {Mug: mug_1, Spatula: spatula_1, TVStand: tvstand_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: mug_1
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: true
goal:
  - {object: spatula_1, in: mug_1}
  - {object: mug_1, "on": tvstand_1}
expert:  # one block per sub-goal
  # [Pick, Spatula]
  - [[GoToObject, spatula_1], [PickupObject, spatula_1]]
  # [Put, Spatula, Mug]
  - [[GoToObject, mug_1], [PutObject, mug_1]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
expert_steps: 82
notes: "Nest into a movable receptacle and carry it (Pick Spatula; Put Spatula Mug; Pick Mug; Put Mug TVStand); after sub-goal 1 the human shifts mug_1 a short way, from coffeemachine_1 to countertop_2."
