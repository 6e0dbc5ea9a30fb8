include: [_common.yaml]
id: bathroom_5_v3_t3
ego: {position: [3.5, 2.0], heading_deg: 0}
human: {position: [2.0, 1.5], heading_deg: 0}
instructions:
  clear: "Take the toilet paper and place it on the shelf. After that, pick up the soap bottle and hold on to it."
  medium: "Could you put the toilet roll on the shelf and then grab the soap bottle for me?"
  vague: "The spare roll should be on the shelf. After that I'll need a bottle of liquid soap, so please keep it in hand."
subgoals:
  - [Pick, ToiletPaper]
  - [Put, ToiletPaper, Shelf]
  - [Pick, SoapBottle]
targets: {ToiletPaper: toiletpaper_1, Shelf: shelf_1, SoapBottle: soapbottle_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: true
goal:
  - {object: toiletpaper_1, "on": shelf_1}
  - {object: soapbottle_1, held: true}
expert:  # one block per sub-goal
  # [Pick, ToiletPaper]
  - [[GoToObject, toiletpaper_1], [PickupObject, toiletpaper_1]]
  # [Put, ToiletPaper, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
expert_steps: 38
notes: "Place, then hold another (Pick ToiletPaper; Put ToiletPaper Shelf; Pick SoapBottle); before the ego starts the human moves soapbottle_1 from toilet_1 to bathtub_1."
