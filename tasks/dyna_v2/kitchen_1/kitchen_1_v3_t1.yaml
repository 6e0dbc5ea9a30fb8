include: [_common.yaml]
id: kitchen_1_v3_t1
ego: {position: [0.25, 2.5], heading_deg: 180}
human: {position: [3.5, 1.25], heading_deg: 0}
instructions:
  clear: "Pick up the egg and put it on the counter top next to the microwave, then pick up the cup and put it on the shelf."
  medium: "Please move the egg to the counter top next to the microwave, and after that my cup to the shelf."
  vague: "Before I sit down, I'd like the egg for breakfast on the counter next to the microwave and my drinking cup on the shelf."
subgoals:
  - [Pick, Egg]
  - [Put, Egg, CounterTop]
  - [Pick, Cup]
  - [Put, Cup, Shelf]
targets: {Egg: egg_1, CounterTop: countertop_1, Cup: cup_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: egg_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, countertop_3], [PutObject, countertop_3]]
    seen_in_expert_run: false
goal:
  - {object: egg_1, "on": CounterTop}
  - {object: cup_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, Cup]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, cup_1], [PickupObject, cup_1]]
  # [Put, Cup, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 49
notes: "Two placements (Pick Egg; Put Egg CounterTop; Pick Cup; Put Cup Shelf); before the ego starts the human moves egg_1 from fridge_1 to countertop_3."
