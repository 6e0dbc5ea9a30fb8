id: smoke_bathroom
benchmark_version: 1
scene: bathroom_1
category: bathroom
ego: {position: [1.25, 1.75], heading_deg: 270}
human: {position: [2.5, 2.0], heading_deg: 0}
instructions:
  clear: "Go to the spray bottle, pick it up, and place it in the bathtub."
  medium: "Would you mind bringing the spray to the bathtub?"
  vague: "The cleaning spray never seems to end up in the bathtub, where it belongs."
subgoals:
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Bathtub]
targets: {SprayBottle: spraybottle_1, Bathtub: bathtub_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: spraybottle_1
    actions: [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: spraybottle_1, in: bathtub_1}
expert:  # one block per sub-goal
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
expert_steps: 8
notes: "Pick and place (Pick SprayBottle; Put SprayBottle Bathtub); before the ego starts the human moves spraybottle_1 from shelf_1 to countertop_1."
