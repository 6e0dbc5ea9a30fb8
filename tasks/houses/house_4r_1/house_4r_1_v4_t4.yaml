include: [_common.yaml]
id: house_4r_1_v4_t4
ego: {position: [2.5, 3.5], heading_deg: 0}
human: {position: [1.25, 7.5], heading_deg: 0}
instructions:
  clear: "Pick up the statue and put it on the counter top next to the dining table in the kitchen, then pick up the fork and put it in the pan."
  medium: "I need the statue on the counter next to the dining table in the kitchen and the fork in the pan, please."
  vague: "Before I sit down, I'd like the little sculpture on the counter next to the dining table in the kitchen and the fork I eat with in the pan."
subgoals:
  - [Pick, Statue]
  - [Put, Statue, CounterTop]
  - [Pick, Fork]
  - [Put, Fork, Pan]
targets: {Statue: statue_1, CounterTop: countertop_3, Fork: fork_1, Pan: pan_1}
external_agent:
  - trigger: {at_step: 24}
    kind: moved_receptacle
    object: fork_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, cup_1], [PickupObject, cup_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: statue_1, "on": CounterTop}
  - {object: fork_1, in: pan_1}
expert:  # one block per sub-goal
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, CounterTop]
  - [[GoToObject, countertop_3], [PutObject, countertop_3]]
  # [Pick, Fork]
  - [[GoToObject, fork_1], [PickupObject, fork_1]]
  # [Put, Fork, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
expert_steps: 56
notes: "Two placements (Pick Statue; Put Statue CounterTop; Pick Fork; Put Fork Pan); at ego step 24 the human carries cup_1 (with fork_1) from fridge_1 to countertop_1."
