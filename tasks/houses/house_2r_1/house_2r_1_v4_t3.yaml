include: [_common.yaml]
id: house_2r_1_v4_t3
ego: {position: [3.75, 1.5], heading_deg: 0}
human: {position: [9.25, 2.75], heading_deg: 270}
instructions:
  clear: "Open the microwave, pick up the egg, put it in the microwave, and close the microwave."
  medium: "Can you put the egg away in the microwave and close it afterwards?"
  vague: "It's time to put the egg for breakfast away in the microwave; make sure it's shut afterwards."
subgoals:
  - [Open, Microwave]
  - [Pick, Egg]
  - [Put, Egg, Microwave]
  - [Close, Microwave]
targets: {Microwave: microwave_1, Egg: egg_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: egg_1
    actions: [[GoToObject, egg_1], [PickupObject, egg_1], [GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
    seen_in_expert_run: false
goal:
  - {object: egg_1, in: microwave_1}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Microwave]
  - [[GoToObject, microwave_1], [PutObject, microwave_1]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 86
notes: "Open, put in, close (Open Microwave; Pick Egg; Put Egg Microwave; Close Microwave); before the ego starts the human carries egg_1 from countertop_2 in the kitchen to coffeetable_1 in the living room."
