include: [_common.yaml]
id: kitchen_2_v3_t1
ego: {position: [2.0, 1.5], heading_deg: 180}
human: {position: [4.75, 2.5], heading_deg: 180}
instructions:
  clear: "Open the refrigerator and pick up the egg. Put it in the microwave, then close the refrigerator."
  medium: "Please take the egg from the refrigerator to the microwave, and close the refrigerator behind you."
  vague: "I don't want the egg for breakfast in the refrigerator any more; it should be in the microwave. And don't leave the refrigerator open."
subgoals:
  - [Open, Fridge]
  - [Pick, Egg]
  - [Put, Egg, Microwave]
  - [Close, Fridge]
targets: {Egg: egg_1, Fridge: fridge_1, Microwave: microwave_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: egg_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: egg_1, in: microwave_1}
  - {object: fridge_1, open: false}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [PutObject, microwave_1]]
  # [Close, Fridge]
  - [[GoToObject, fridge_1], [CloseObject, fridge_1]]
expert_steps: 36
notes: "Take out of a closed receptacle, close it (Open Fridge; Pick Egg; Put Egg Microwave; Close Fridge); before the ego starts the human moves egg_1 from bowl_1 to shelf_1."
