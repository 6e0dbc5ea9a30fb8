include: [_common.yaml]
id: kitchen_2_v3_t5
ego: {position: [2.0, 1.25], heading_deg: 0}
human: {position: [4.25, 2.75], heading_deg: 180}
instructions:
  clear: "First pick up the egg and place it in the microwave. Next, pick up the kettle and place it on the counter top next to the coffee machine."
  medium: "I need the egg in the microwave and the kettle on the counter next to the coffee maker, please."
  vague: "Before I sit down, I'd like the egg for breakfast in the microwave and the thing I boil water in on the counter top next to the coffee maker."
subgoals:
  - [Pick, Egg]
  - [Put, Egg, Microwave]
  - [Pick, Kettle]
  - [Put, Kettle, CounterTop]
targets: {Egg: egg_1, Microwave: microwave_1, Kettle: kettle_1, CounterTop: countertop_2}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: egg_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: true
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, diningtable_1],
              [PutObject, diningtable_1]]
    seen_in_expert_run: true
goal:
  - {object: egg_1, in: microwave_1}
  - {object: kettle_1, "on": CounterTop}
expert:  # one block per sub-goal
  # [Pick, Egg]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [PutObject, microwave_1]]
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
expert_steps: 43
notes: "Two placements (Pick Egg; Put Egg Microwave; Pick Kettle; Put Kettle CounterTop); before the ego starts the human shuts egg_1 away in fridge_1 (from bowl_1); after sub-goal 2 the human moves kettle_1 from stove_1 to diningtable_1."
