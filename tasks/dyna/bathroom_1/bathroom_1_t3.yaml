include: [_common.yaml]
id: bathroom_1_t3
ego: {position: [2.0, 1.25], heading_deg: 0}
human: {position: [1.75, 1.5], heading_deg: 0}
instructions:
  clear: "Pick up the toilet paper from the toilet and put it in the bathtub, then pick up the soap bottle and put it on the toilet."
  medium: "I need the toilet roll from the toilet in the bathtub and the soap bottle on the toilet, please."
  vague: "Let's tidy up: the spare roll from the toilet goes in the bathtub, and the liquid soap belongs on the toilet."
subgoals:
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, Bathtub]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Toilet]
targets: {ToiletPaper: toiletpaper_1, Bathtub: bathtub_1, SoapBottle: soapbottle_1, Toilet: toilet_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: toiletpaper_1
    actions: [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1], [GoToObject, toilet_1],
              [PutObject, toilet_1]]
    seen_in_expert_run: false
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, drawer_1],
              [OpenObject, drawer_1], [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: toiletpaper_1, in: bathtub_1}
  - {object: soapbottle_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, ToiletPaper]
  - [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1]]
  # [Put, ToiletPaper, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 15
notes: "Two placements (Pick ToiletPaper; Put ToiletPaper Bathtub; Pick SoapBottle; Put SoapBottle Toilet); before the ego starts the human shifts toiletpaper_1 to another spot on toilet_1; after sub-goal 1 the human shuts soapbottle_1 away in drawer_1 (from countertop_1)."
