include: [_common.yaml]
id: house_3r_2_v4_t3
ego: {position: [1.25, 3.25], heading_deg: 180}
human: {position: [1.25, 8.25], heading_deg: 0}
instructions:
  clear: "Open the microwave, pick up the egg, and put it in the microwave; leave the microwave open."
  medium: "Please put the egg in the microwave and leave the microwave open."
  vague: "I'd like the egg for breakfast in the microwave, and leave it open so I can check on it."
subgoals:
  - [Open, Microwave]
  - [Pick, Egg]
  - [Put, Egg, Microwave]
targets: {Microwave: microwave_1, Egg: egg_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: egg_1
    actions: [[GoToObject, egg_1], [PickupObject, egg_1], [GoToObject, shelf_3], [PutObject, shelf_3]]
    seen_in_expert_run: false
goal:
  - {object: egg_1, in: microwave_1}
  - {object: microwave_1, open: true}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Microwave]
  - [[GoToObject, microwave_1], [PutObject, microwave_1]]
expert_steps: 129
notes: "Open and put in (Open Microwave; Pick Egg; Put Egg Microwave); before the ego starts the human carries egg_1 from countertop_2 in the kitchen to shelf_3 in the bedroom."
