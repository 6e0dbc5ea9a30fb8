include: [_common.yaml]
id: house_3r_0_v4_t4
ego: {position: [1.25, 1.5], heading_deg: 0}
human: {position: [3.5, 10.0], heading_deg: 90}
instructions:
  clear: "First pick up the statue and place it on the TV stand. Next, pick up the tomato from the pan in the kitchen and place it on the desk."
  medium: "I need the statue on the TV stand and the tomato from the pan in the kitchen on the desk, please."
  vague: "Let's tidy up: the little sculpture goes on the TV stand, and the tomato for the salad from the pan belongs on the desk."
subgoals:
  - [Pick, Statue]
  - [Put, Statue, TVStand]
  - [Pick, Tomato]
  - [Put, Tomato, Desk]
targets: {Statue: statue_1, TVStand: tvstand_1, Tomato: tomato_2, Desk: desk_1}
external_agent:
  - trigger: {at_step: 14}
    kind: moved_receptacle
    object: tomato_2
    actions: [[GoToObject, pan_1], [PickupObject, pan_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: true
goal:
  - {object: statue_1, "on": tvstand_1}
  - {object: tomato_2, "on": desk_1}
expert:  # one block per sub-goal
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
  # [Pick, Tomato]
  - [[GoToObject, tomato_2], [PickupObject, tomato_2], [GoToObject, tomato_2], [PickupObject, tomato_2]]
  # [Put, Tomato, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
expert_steps: 125
notes: "Two placements (Pick Statue; Put Statue TVStand; Pick Tomato; Put Tomato Desk); at ego step 14 the human carries pan_1 (with tomato_2) from stove_1 to countertop_2."
