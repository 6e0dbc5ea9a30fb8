id: house_4_t1
benchmark_version: 1
scene: house_4
category: house
ego: {position: [3.25, 3.0], heading_deg: 270}
human: {position: [7.0, 1.0], heading_deg: 0}
instructions:
  clear: "Pick up the dish sponge and put it on the counter top in the bathroom."
  medium: "Could you put the sponge on the counter in the bathroom?"
  vague: "I can never find the thing I scrub dishes with when I need it. It should live on the counter in the bathroom."
subgoals:
  - [Pick, DishSponge]
  - [Put, DishSponge, CounterTop]
targets: {DishSponge: dishsponge_1, CounterTop: countertop_4}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: dishsponge_1
    actions: [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1], [GoToObject, sidetable_4],
              [PutObject, sidetable_4]]
    seen_in_expert_run: true
goal:
  - {object: dishsponge_1, "on": countertop_4}
expert:  # one block per sub-goal
  # [Pick, DishSponge]
  - [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, CounterTop]
  - [[GoToObject, countertop_4], [PutObject, countertop_4]]
expert_steps: 83
notes: "Pick and place (Pick DishSponge; Put DishSponge CounterTop); before the ego starts the human carries dishsponge_1 from sink_1 in the kitchen to sidetable_4 in the bedroom."
