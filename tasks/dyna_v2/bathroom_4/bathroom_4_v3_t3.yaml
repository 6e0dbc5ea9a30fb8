include: [_common.yaml]
id: bathroom_4_v3_t3
ego: {position: [4.25, 1.0], heading_deg: 90}
human: {position: [2.0, 2.75], heading_deg: 0}
instructions:
  clear: "First pick up the candle from the counter top and place it on the toilet. Next, pick up the toilet paper from the shelf and place it in the bathtub."
  medium: "I need the candle from the counter on the toilet and the toilet paper from the shelf in the bathtub, please."
  vague: "Let's tidy up: the thing I light in the evening from the counter top goes on the toilet, and the spare roll from the shelf belongs in the bathtub."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Toilet]
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, Bathtub]
targets: {Candle: candle_1, Toilet: toilet_1, ToiletPaper: toiletpaper_1, Bathtub: bathtub_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: toiletpaper_1
    actions: [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: candle_1, "on": toilet_1}
  - {object: toiletpaper_1, in: bathtub_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, ToiletPaper]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1]]
  # [Put, ToiletPaper, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
expert_steps: 37
notes: "Two placements (Pick Candle; Put Candle Toilet; Pick ToiletPaper; Put ToiletPaper Bathtub); before the ego starts the human shuts toiletpaper_1 away in cabinet_1 (from shelf_1)."
