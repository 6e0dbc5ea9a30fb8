include: [_common.yaml]
id: kitchen_1_v3_t1
ego: {position: [1.25, 2.5], heading_deg: 180}
human: {position: [3.5, 0.5], heading_deg: 180}
instructions:
  clear: "Pick up the lettuce and place it in the pan. Then pick up the pan and set it on the counter top next to the coffee machine."
  medium: "Could you drop the lettuce in the pan and carry the pan over to the counter next to the coffee machine?"
  vague: "I'm done with the head of salad for now. Keep it in the pan, and I'd like the pan on the counter next to the coffee maker."
subgoals:
  - [Pick, Lettuce]
  - [Put, Lettuce, Pan]
  - [Pick, Pan]
  - [Put, Pan, CounterTop]
targets: {Pan: pan_1, Lettuce: lettuce_1, CounterTop: countertop_3}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: lettuce_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, lettuce_1], [PickupObject, lettuce_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, countertop_3], [PutObject, countertop_3]]
    seen_in_expert_run: false
goal:
  - {object: lettuce_1, in: pan_1}
  - {object: pan_1, "on": CounterTop}
expert:  # one block per sub-goal
  # [Pick, Lettuce]
  - [[GoToObject, lettuce_1], [PickupObject, lettuce_1]]
  # [Put, Lettuce, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Pick, Pan]
  - [[GoToObject, pan_1], [PickupObject, pan_1]]
  # [Put, Pan, CounterTop]
  - [[GoToObject, countertop_3], [PutObject, countertop_3]]
expert_steps: 45
notes: "Nest into a movable receptacle and carry it (Pick Lettuce; Put Lettuce Pan; Pick Pan; Put Pan CounterTop); before the ego starts the human moves lettuce_1 from fridge_1 to countertop_3."
