include: [_common.yaml]
id: house_8r_2_v4_t4
ego: {position: [3.25, 0.5], heading_deg: 90}
human: {position: [2.25, 7.75], heading_deg: 180}
instructions:
  clear: "Pick up the bread and place it in the pan. Then pick up the pan and set it on the shelf next to the refrigerator in the kitchen."
  medium: "Please put the bread in the pan, and then move the pan to the shelf next to the refrigerator in the kitchen."
  vague: "The loaf should be kept in the pan, and the pan itself belongs on the shelf next to the fridge in the kitchen."
subgoals:
  - [Pick, Bread]
  - [Put, Bread, Pan]
  - [Pick, Pan]
  - [Put, Pan, Shelf]
targets: {Pan: pan_1, Bread: bread_1, Shelf: shelf_2}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: pan_1
    actions: [[GoToObject, pan_1], [PickupObject, pan_1], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: bread_1, in: pan_1}
  - {object: pan_1, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, Bread]
  - [[GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Pick, Pan]
  - [[GoToObject, pan_1], [PickupObject, pan_1]]
  # [Put, Pan, Shelf]
  - [[GoToObject, shelf_2], [PutObject, shelf_2]]
expert_steps: 69
notes: "Nest into a movable receptacle and carry it (Pick Bread; Put Bread Pan; Pick Pan; Put Pan Shelf); after sub-goal 2 the human carries pan_1 (with bread_1 in it) from stove_1 to countertop_1."
