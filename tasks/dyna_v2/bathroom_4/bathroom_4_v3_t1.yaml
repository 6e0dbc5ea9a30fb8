include: [_common.yaml]
id: bathroom_4_v3_t1
ego: {position: [3.75, 2.5], heading_deg: 90}
human: {position: [1.25, 3.0], heading_deg: 90}
instructions:
  clear: "First pick up the towel and place it in the bathtub. Next, pick up the soap bottle and place it on the shelf."
  medium: "Please move the towel to the bathtub, and after that the soap bottle to the shelf."
  vague: "Things are all over the place in the bathroom. The big towel for after a bath should be in the bathtub, and I'd like the liquid soap on the shelf too."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Shelf]
targets: {Towel: towel_1, Bathtub: bathtub_1, SoapBottle: soapbottle_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1],
              [PickupObject, soapbottle_1], [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: false
goal:
  - {object: towel_1, in: bathtub_1}
  - {object: soapbottle_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 36
notes: "Two placements (Pick Towel; Put Towel Bathtub; Pick SoapBottle; Put SoapBottle Shelf); before the ego starts the human moves soapbottle_1 from drawer_1 to bathtub_1."
