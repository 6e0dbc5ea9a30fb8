include: [_common.yaml]
id: house_4r_1_v5_t2
ego: {position: [1.5, 3.25], heading_deg: 180}
human: {position: [1.5, 7.0], heading_deg: 90}
instructions:
  clear: "Pick up the spoon and put it in the mug, then pick up the mug and put it in the refrigerator."
  medium: "Could you drop the spoon in the mug and carry the mug over to the refrigerator?"
  vague: "I'm done with the spoon I stir my tea with for now. Keep it in the mug, and I'd like the mug in the fridge."
subgoals:
  - [Pick, Spoon]
  - [Put, Spoon, Mug]
  - [Pick, Mug]
  - [Put, Mug, Fridge]
targets: {Mug: mug_1, Spoon: spoon_1, Fridge: fridge_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: mug_1
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, coffeemachine_1],
              [PutObject, coffeemachine_1]]
    seen_in_expert_run: true
goal:
  - {object: spoon_1, in: mug_1}
  - {object: mug_1, in: fridge_1}
expert:  # one block per sub-goal
  # [Pick, Spoon]
  - [[GoToObject, spoon_1], [PickupObject, spoon_1]]
  # [Put, Spoon, Mug]
  - [[GoToObject, mug_1], [PutObject, mug_1]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [PutObject, fridge_1]]
expert_steps: 54
notes: "Nest into a movable receptacle and carry it (Pick Spoon; Put Spoon Mug; Pick Mug; Put Mug Fridge); after sub-goal 2 the human carries mug_1 (with spoon_1 in it) from shelf_3 to coffeemachine_1."
