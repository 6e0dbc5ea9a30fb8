include: [_common.yaml]
id: bathroom_2_t3
ego: {position: [1.25, 1.75], heading_deg: 0}
human: {position: [1.5, 2.25], heading_deg: 90}
instructions:
  clear: "Pick up the hand towel and put it in the bathtub, then pick up the tissue box and put it on the toilet."
  medium: "I need the hand towel in the bathtub and the tissue box on the toilet, please."
  vague: "Things are all over the place in the bathroom. The small towel for my hands should be in the bathtub, and I'd like the box of tissues on the toilet too."
subgoals:
  - [Pick, HandTowel]
  - [Put, HandTowel, Bathtub]
  - [Pick, TissueBox]
  - [Put, TissueBox, Toilet]
targets: {HandTowel: handtowel_1, Bathtub: bathtub_1, TissueBox: tissuebox_1, Toilet: toilet_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: tissuebox_1
    actions: [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: handtowel_1, in: bathtub_1}
  - {object: tissuebox_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, HandTowel]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, handtowel_1],
     [PickupObject, handtowel_1]]
  # [Put, HandTowel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 18
notes: "Two placements (Pick HandTowel; Put HandTowel Bathtub; Pick TissueBox; Put TissueBox Toilet); before the ego starts the human shifts tissuebox_1 to another spot on countertop_1."
