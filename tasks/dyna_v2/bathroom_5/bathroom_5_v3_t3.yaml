include: [_common.yaml]
id: bathroom_5_v3_t3
ego: {position: [3.5, 3.25], heading_deg: 270}
human: {position: [1.5, 2.0], heading_deg: 0}
instructions:
  clear: "Pick up the cloth and put it on the shelf, then pick up the toilet paper and put it on the toilet."
  medium: "Could you put the cloth on the shelf and the toilet paper on the toilet?"
  vague: "Before I sit down, I'd like the cleaning rag on the shelf and the spare roll on the toilet."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Shelf]
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, Toilet]
targets: {Cloth: cloth_1, Shelf: shelf_1, ToiletPaper: toiletpaper_1, Toilet: toilet_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: closed_receptacle
    object: toiletpaper_1
    actions: [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1], [GoToObject, drawer_1],
              [OpenObject, drawer_1], [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: cloth_1, "on": shelf_1}
  - {object: toiletpaper_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, ToiletPaper]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1]]
  # [Put, ToiletPaper, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 36
notes: "Two placements (Pick Cloth; Put Cloth Shelf; Pick ToiletPaper; Put ToiletPaper Toilet); after sub-goal 2 the human shuts toiletpaper_1 away in drawer_1 (from bathtub_1)."
