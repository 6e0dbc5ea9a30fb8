include: [_common.yaml]
id: bathroom_3_t2
ego: {position: [2.0, 1.25], heading_deg: 180}
human: {position: [1.5, 1.25], heading_deg: 180}
instructions:
  clear: "First pick up the towel and place it in the bathtub. Next, pick up the spray bottle and place it on the toilet."
  medium: "I need my towel in the bathtub and the spray bottle on the toilet, please."
  vague: "Let's tidy up: the big towel for after a bath goes in the bathtub, and the cleaning spray belongs on the toilet."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Toilet]
targets: {Towel: towel_1, Bathtub: bathtub_1, SprayBottle: spraybottle_1, Toilet: toilet_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: spraybottle_1
    actions: [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: towel_1, in: bathtub_1}
  - {object: spraybottle_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 21
notes: "Two placements (Pick Towel; Put Towel Bathtub; Pick SprayBottle; Put SprayBottle Toilet); before the ego starts the human moves spraybottle_1 from shelf_1 to countertop_1."
