include: [_common.yaml]
id: bathroom_6_v3_t2
ego: {position: [4.0, 1.75], heading_deg: 270}
human: {position: [2.0, 0.75], heading_deg: 90}
instructions:
  clear: "Pick up the spray bottle and put it on the toilet, then pick up the soap bar and put it on the shelf."
  medium: "Could you put the spray on the toilet and the soap bar on the shelf?"
  vague: "Before I sit down, I'd like the cleaning spray on the toilet and the soap I wash my hands with on the shelf."
subgoals:
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Toilet]
  - [Pick, SoapBar]
  - [Put, SoapBar, Shelf]
targets: {SprayBottle: spraybottle_1, Toilet: toilet_1, SoapBar: soapbar_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: soapbar_1
    actions: [[GoToObject, soapbar_1], [PickupObject, soapbar_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: spraybottle_1, "on": toilet_1}
  - {object: soapbar_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, SoapBar]
  - [[GoToObject, soapbar_1], [PickupObject, soapbar_1]]
  # [Put, SoapBar, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 36
notes: "Two placements (Pick SprayBottle; Put SprayBottle Toilet; Pick SoapBar; Put SoapBar Shelf); before the ego starts the human shifts soapbar_1 a short way, from sink_1 to countertop_1."
