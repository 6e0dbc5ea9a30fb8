include: [_common.yaml]
id: bathroom_6_v3_t3
ego: {position: [3.25, 2.25], heading_deg: 0}
human: {position: [2.75, 0.75], heading_deg: 90}
instructions:
  clear: "First pick up the spray bottle and place it on the toilet. Next, pick up the soap bar and place it on the counter top."
  medium: "I need the spray bottle on the toilet and the soap bar on the counter top, please."
  vague: "Let's tidy up: the cleaning spray goes on the toilet, and the soap I wash my hands with belongs on the counter top."
subgoals:
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Toilet]
  - [Pick, SoapBar]
  - [Put, SoapBar, CounterTop]
targets: {SprayBottle: spraybottle_1, Toilet: toilet_1, SoapBar: soapbar_1, CounterTop: countertop_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: soapbar_1
    actions: [[GoToObject, soapbar_1], [PickupObject, soapbar_1], [GoToObject, drawer_1], [OpenObject, drawer_1],
              [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: spraybottle_1, "on": toilet_1}
  - {object: soapbar_1, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, SoapBar]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbar_1], [PickupObject, soapbar_1]]
  # [Put, SoapBar, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 40
notes: "Two placements (Pick SprayBottle; Put SprayBottle Toilet; Pick SoapBar; Put SoapBar CounterTop); before the ego starts the human shuts soapbar_1 away in drawer_1 (from sink_1)."
