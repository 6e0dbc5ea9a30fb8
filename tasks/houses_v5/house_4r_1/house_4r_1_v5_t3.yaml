include: [_common.yaml]
id: house_4r_1_v5_t3
ego: {position: [2.0, 3.5], heading_deg: 0}
human: {position: [1.75, 6.75], heading_deg: 270}
instructions:
  clear: "Pick up the bread and place it in the pot. Then pick up the pot and set it on the counter top next to the microwave in the kitchen."
  medium: "Please put the bread in the pot, and then move the pot to the counter top next to the microwave in the kitchen."
  vague: "When you tidy up, the loaf goes in the pot; then the pot can go on the counter next to the microwave in the kitchen."
subgoals:
  - [Pick, Bread]
  - [Put, Bread, Pot]
  - [Pick, Pot]
  - [Put, Pot, CounterTop]
targets: {Pot: pot_1, Bread: bread_1, CounterTop: countertop_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: bread_1
    actions: [[GoToObject, bread_1], [PickupObject, bread_1], [GoToObject, countertop_4], [PutObject, countertop_4]]
    seen_in_expert_run: true
goal:
  - {object: bread_1, in: pot_1}
  - {object: pot_1, "on": CounterTop}
expert:  # one block per sub-goal
  # [Pick, Bread]
  - [[GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, Pot]
  - [[GoToObject, pot_1], [PutObject, pot_1]]
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 98
notes: "Nest into a movable receptacle and carry it (Pick Bread; Put Bread Pot; Pick Pot; Put Pot CounterTop); before the ego starts the human carries bread_1 from sink_1 in the kitchen to countertop_4 in the bathroom."
