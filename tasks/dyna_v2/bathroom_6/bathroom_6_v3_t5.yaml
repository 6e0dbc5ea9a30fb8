include: [_common.yaml]
id: bathroom_6_v3_t5
ego: {position: [3.5, 0.75], heading_deg: 180}
human: {position: [2.5, 0.5], heading_deg: 0}
instructions:
  clear: "First pick up the soap bar and place it in the drawer. Next, pick up the spray bottle and place it on the toilet."
  medium: "Could you put the soap bar in the drawer and the spray on the toilet?"
  vague: "Things are all over the place in the bathroom. The soap I wash my hands with should be in the drawer, and I'd like the cleaning spray on the toilet too."
subgoals:
  - [Pick, SoapBar]
  - [Put, SoapBar, Drawer]
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Toilet]
targets: {SoapBar: soapbar_1, Drawer: drawer_1, SprayBottle: spraybottle_1, Toilet: toilet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: spraybottle_1
    actions: [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: soapbar_1, in: drawer_1}
  - {object: spraybottle_1, "on": toilet_1}
expert:  # one block per sub-goal
  # [Pick, SoapBar]
  - [[GoToObject, soapbar_1], [PickupObject, soapbar_1]]
  # [Put, SoapBar, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [PutObject, drawer_1]]
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
expert_steps: 40
notes: "Two placements (Pick SoapBar; Put SoapBar Drawer; Pick SprayBottle; Put SprayBottle Toilet); after sub-goal 1 the human moves spraybottle_1 from bathtub_1 to countertop_1."
