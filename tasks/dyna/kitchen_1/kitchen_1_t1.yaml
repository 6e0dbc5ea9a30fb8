include: [_common.yaml]
id: kitchen_1_t1
ego: {position: [1.0, 2.25], heading_deg: 90}
human: {position: [4.0, 0.75], heading_deg: 90}
instructions:
  clear: "Pick up the spoon and place it in the pan. Then pick up the pan and set it on the counter top next to the coffee machine."
  medium: "Could you drop the spoon in the pan and carry the pan over to the counter next to the coffee maker?"
  vague: "I'm done with the spoon I stir my tea with for now. Keep it in the pan, and I'd like the pan on the counter top next to the coffee maker."
subgoals:
  - [Pick, Spoon]
  - [Put, Spoon, Pan]
  - [Pick, Pan]
  - [Put, Pan, CounterTop]
targets: {Pan: pan_1, Spoon: spoon_1, CounterTop: countertop_3}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: pan_1
    actions: [[GoToObject, pan_1], [PickupObject, pan_1], [GoToObject, diningtable_1], [PutObject, diningtable_1]]
    seen_in_expert_run: true
goal:
  - {object: spoon_1, in: pan_1}
  - {object: pan_1, "on": countertop_3}
expert:  # one block per sub-goal
  # [Pick, Spoon]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, spoon_1], [PickupObject, spoon_1]]
  # [Put, Spoon, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Pick, Pan]
  - [[GoToObject, pan_1], [PickupObject, pan_1]]
  # [Put, Pan, CounterTop]
  - [[GoToObject, countertop_3], [PutObject, countertop_3]]
expert_steps: 32
notes: "Nest into a movable receptacle and carry it (Pick Spoon; Put Spoon Pan; Pick Pan; Put Pan CounterTop); after sub-goal 2 the human carries pan_1 (with spoon_1 in it) from shelf_1 to diningtable_1."
