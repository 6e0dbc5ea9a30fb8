include: [_common.yaml]
id: bathroom_1_t2
ego: {position: [0.75, 1.0], heading_deg: 270}
human: {position: [2.25, 2.0], heading_deg: 180}
instructions:
  clear: "Take the hand towel and place it in the bathtub. After that, pick up the tissue box and hold on to it."
  medium: "Please set the hand towel in the bathtub; after that, I'd like you to hold the tissue box."
  vague: "The small towel for my hands should be in the bathtub. After that I'll need a box of tissues, so please keep it in hand."
subgoals:
  - [Pick, HandTowel]
  - [Put, HandTowel, Bathtub]
  - [Pick, TissueBox]
targets: {HandTowel: handtowel_1, Bathtub: bathtub_1, TissueBox: tissuebox_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: tissuebox_1
    actions: [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: handtowel_1, in: bathtub_1}
  - {object: tissuebox_1, held: true}
expert:  # one block per sub-goal
  # [Pick, HandTowel]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, handtowel_1],
     [PickupObject, handtowel_1]]
  # [Put, HandTowel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
expert_steps: 17
notes: "Place, then hold another (Pick HandTowel; Put HandTowel Bathtub; Pick TissueBox); before the ego starts the human shifts tissuebox_1 to another spot on shelf_1."
