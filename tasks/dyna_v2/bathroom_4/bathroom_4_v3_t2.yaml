include: [_common.yaml]
id: bathroom_4_v3_t2
ego: {position: [3.75, 1.25], heading_deg: 90}
human: {position: [1.5, 3.0], heading_deg: 0}
instructions:
  clear: "First pick up the towel and place it in the bathtub. Next, pick up the soap bottle and place it on the shelf."
  medium: "Could you put my towel in the bathtub and the soap bottle on the shelf?"
  vague: "Things are all over the place in the bathroom. The big towel for after a bath should be in the bathtub, and I'd like the liquid soap on the shelf too."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Shelf]
targets: {Towel: towel_1, Bathtub: bathtub_1, SoapBottle: soapbottle_1, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: soapbottle_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1],
              [PickupObject, soapbottle_1], [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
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
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 40
notes: "Two placements (Pick Towel; Put Towel Bathtub; Pick SoapBottle; Put SoapBottle Shelf); after sub-goal 2 the human shifts soapbottle_1 a short way, from drawer_1 to cabinet_1."
