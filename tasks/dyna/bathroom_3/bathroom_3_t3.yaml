include: [_common.yaml]
id: bathroom_3_t3
ego: {position: [0.75, 1.75], heading_deg: 0}
human: {position: [1.75, 1.25], heading_deg: 270}
instructions:
  clear: "First pick up the spray bottle and place it on the toilet. Next, pick up the hand towel and place it in the bathtub."
  medium: "I need the spray bottle on the toilet and the hand towel in the bathtub, please."
  vague: "Things are all over the place in the bathroom. The cleaning spray should be on the toilet, and I'd like the small towel for my hands in the bathtub too."
subgoals:
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Toilet]
  - [Pick, HandTowel]
  - [Put, HandTowel, Bathtub]
targets: {SprayBottle: spraybottle_1, Toilet: toilet_1, HandTowel: handtowel_1, Bathtub: bathtub_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: spraybottle_1
    actions: [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: spraybottle_1, "on": toilet_1}
  - {object: handtowel_1, in: bathtub_1}
expert:  # one block per sub-goal
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, HandTowel]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, handtowel_1],
     [PickupObject, handtowel_1]]
  # [Put, HandTowel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
expert_steps: 16
notes: "Two placements (Pick SprayBottle; Put SprayBottle Toilet; Pick HandTowel; Put HandTowel Bathtub); before the ego starts the human moves spraybottle_1 from shelf_1 to countertop_1."
