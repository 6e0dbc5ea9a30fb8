include: [_common.yaml]
id: house_3r_2_v4_t4
ego: {position: [1.25, 3.75], heading_deg: 0}
human: {position: [2.25, 8.5], heading_deg: 270}
instructions:
  clear: "First pick up the newspaper and place it on the bed. Next, pick up the bread from the pot in the kitchen and place it on the plate."
  medium: "I need the newspaper on the bed and the bread from the pot in the kitchen on the plate, please."
  vague: "Before I sit down, I'd like today's paper on the bed and the loaf from the pot on the plate."
subgoals:
  - [Pick, Newspaper]
  - [Put, Newspaper, Bed]
  - [Pick, Bread]
  - [Put, Bread, Plate]
targets: {Newspaper: newspaper_1, Bed: bed_1, Bread: bread_2, Plate: plate_1}
external_agent:
  - trigger: {at_step: 12}
    kind: moved_receptacle
    object: bread_2
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, pot_1], [PickupObject, pot_1],
              [GoToObject, cabinet_2], [CloseObject, cabinet_2], [GoToObject, countertop_2],
              [PutObject, countertop_2]]
    seen_in_expert_run: false
goal:
  - {object: newspaper_1, "on": bed_1}
  - {object: bread_2, "on": plate_1}
expert:  # one block per sub-goal
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
  # [Pick, Bread]
  - [[GoToObject, bread_2], [PickupObject, bread_2]]
  # [Put, Bread, Plate]
  - [[GoToObject, plate_1], [PutObject, plate_1]]
expert_steps: 97
notes: "Two placements (Pick Newspaper; Put Newspaper Bed; Pick Bread; Put Bread Plate); at ego step 12 the human carries pot_1 (with bread_2) from cabinet_2 to countertop_2."
