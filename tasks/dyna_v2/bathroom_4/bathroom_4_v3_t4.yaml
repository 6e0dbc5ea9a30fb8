include: [_common.yaml]
id: bathroom_4_v3_t4
ego: {position: [3.25, 1.0], heading_deg: 270}
human: {position: [0.75, 3.0], heading_deg: 180}
instructions:
  clear: "First pick up the tissue box and place it on the counter top. Next, pick up the soap bottle and place it on the shelf."
  medium: "Please move the tissue box to the counter top, and after that the soap bottle to the shelf."
  vague: "Before I sit down, I'd like the box of tissues on the counter top and the liquid soap on the shelf."
subgoals:
  - [Pick, TissueBox]
  - [Put, TissueBox, CounterTop]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Shelf]
targets: {TissueBox: tissuebox_1, CounterTop: countertop_1, SoapBottle: soapbottle_1, Shelf: shelf_1}
external_agent:
  - trigger: {at_step: 11}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1],
              [PickupObject, soapbottle_1], [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, bathtub_1],
              [PutObject, bathtub_1]]
    seen_in_expert_run: true
goal:
  - {object: tissuebox_1, "on": countertop_1}
  - {object: soapbottle_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, SoapBottle]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 40
notes: "Two placements (Pick TissueBox; Put TissueBox CounterTop; Pick SoapBottle; Put SoapBottle Shelf); at ego step 11 the human moves soapbottle_1 from drawer_1 to bathtub_1."
