include: [_common.yaml]
id: gen_kitchen_1_t1
ego: {position: [5.25, 2.25], heading_deg: 270}
human: {position: [0.5, 2.5], heading_deg: 270}
instructions:
  clear: "Open the microwave, pick up the egg, put it in the microwave, and close the microwave."
  medium: "Please store the egg in the microwave; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put the egg for breakfast away in the microwave; make sure it's shut afterwards."
subgoals:
  - [Open, Microwave]
  - [Pick, Egg]
  - [Put, Egg, Microwave]
  - [Close, Microwave]
targets: {Microwave: microwave_1, Egg: egg_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: egg_1
    actions: [[GoToObject, egg_1], [PickupObject, egg_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: true
goal:
  - {object: egg_1, in: microwave_1}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Egg]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Microwave]
  - [[GoToObject, microwave_1], [PutObject, microwave_1]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 36
notes: "Open, put in, close (Open Microwave; Pick Egg; Put Egg Microwave; Close Microwave); after sub-goal 1 the human shuts egg_1 away in fridge_1 (from diningtable_1)."
