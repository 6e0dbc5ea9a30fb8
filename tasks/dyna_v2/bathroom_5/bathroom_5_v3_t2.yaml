include: [_common.yaml]
id: bathroom_5_v3_t2
ego: {position: [2.75, 2.5], heading_deg: 270}
human: {position: [2.0, 2.25], heading_deg: 0}
instructions:
  clear: "First pick up the toilet paper and place it on the counter top. Next, pick up the cloth and place it on the toilet."
  medium: "I need the toilet paper on the counter and the cloth on the toilet, please."
  vague: "Let's tidy up: the spare roll goes on the counter top, and the cleaning rag belongs on the toilet."
subgoals:
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, CounterTop]
  - [Pick, Cloth]
  - [Put, Cloth, Toilet]
targets: {ToiletPaper: toiletpaper_1, CounterTop: countertop_1, Cloth: cloth_1, Toilet: toilet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: cloth_1
    actions: [[GoToObject, cloth_1], [PickupObject, cloth_1], [GoToObject, bathtub_1], [PutObject, bathtub_1]]
    seen_in_expert_run: true
goal:
  - {object: toiletpaper_1, "on": countertop_1}
  - {object: cloth_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, ToiletPaper]
  - [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1]]
  # [Put, ToiletPaper, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, Cloth]
  - [[GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 37
notes: "Two placements (Pick ToiletPaper; Put ToiletPaper CounterTop; Pick Cloth; Put Cloth Toilet); after sub-goal 1 the human shifts cloth_1 a short way, from sink_1 to bathtub_1."
