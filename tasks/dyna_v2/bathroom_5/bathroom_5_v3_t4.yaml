include: [_common.yaml]
id: bathroom_5_v3_t4
ego: {position: [2.75, 2.5], heading_deg: 0}
human: {position: [2.25, 2.5], heading_deg: 90}
instructions:
  clear: "Pick up the cloth and put it on the toilet, then pick up the toilet paper and keep holding it."
  medium: "Please set the cloth on the toilet; after that, I'd like you to hold the toilet roll."
  vague: "The cleaning rag should be on the toilet. After that I'll need a fresh roll, so please keep it in hand."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Toilet]
  - [Pick, ToiletPaper]
targets: {Cloth: cloth_1, Toilet: toilet_1, ToiletPaper: toiletpaper_1}
external_agent:
  - trigger: {at_step: 19}
    kind: other_carrier
    object: toiletpaper_1
    actions: [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1], [GoToObject, shelf_1],
              [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: cloth_1, "on": toilet_1}
  - {object: toiletpaper_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, ToiletPaper]
  - [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1], [GoToObject, toiletpaper_1],
     [PickupObject, toiletpaper_1]]
expert_steps: 39
notes: "Place, then hold another (Pick Cloth; Put Cloth Toilet; Pick ToiletPaper); at ego step 19 the human moves toiletpaper_1 from bathtub_1 to shelf_1."
