include: [_common.yaml]
id: bathroom_2_t4
ego: {position: [1.0, 1.5], heading_deg: 180}
human: {position: [1.0, 2.5], heading_deg: 90}
instructions:
  clear: "Pick up the toilet paper from the shelf and put it on the toilet, then pick up the cloth from the shelf and put it on the counter top."
  medium: "I need the toilet paper from the shelf on the toilet and the cloth from the shelf on the counter top, please."
  vague: "Things are all over the place in the bathroom. The spare roll from the shelf should be on the toilet, and I'd like the cleaning rag from the shelf on the counter too."
subgoals:
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, Toilet]
  - [Pick, Cloth]
  - [Put, Cloth, CounterTop]
targets: {ToiletPaper: toiletpaper_3, Toilet: toilet_1, Cloth: cloth_2, CounterTop: countertop_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: toiletpaper_3
    actions: [[GoToObject, toiletpaper_3], [PickupObject, toiletpaper_3], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: false
  - trigger: {after_subgoal: 2}
    kind: closed_receptacle
    object: cloth_2
    actions: [[GoToObject, cloth_2], [PickupObject, cloth_2], [GoToObject, cabinet_1], [OpenObject, cabinet_1],
              [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: toiletpaper_3, "on": toilet_1}
  - {object: cloth_2, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, ToiletPaper]
  - [[GoToObject, toiletpaper_3], [PickupObject, toiletpaper_3]]
  # [Put, ToiletPaper, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, Cloth]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, cloth_2], [PickupObject, cloth_2]]
  # [Put, Cloth, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 17
notes: "Two placements (Pick ToiletPaper; Put ToiletPaper Toilet; Pick Cloth; Put Cloth CounterTop); before the ego starts the human moves toiletpaper_3 from shelf_1 to bathtub_1; after sub-goal 2 the human shuts cloth_2 away in cabinet_1 (from shelf_1)."
