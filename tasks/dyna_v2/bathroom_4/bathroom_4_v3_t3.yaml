include: [_common.yaml]
id: bathroom_4_v3_t3
ego: {position: [3.25, 1.25], heading_deg: 0}
human: {position: [1.5, 3.0], heading_deg: 0}
instructions:
  clear: "Pick up the soap bottle and put it on the toilet, then pick up the soap bar from the bathtub and put it in the sink."
  medium: "I need the soap bottle on the toilet and the soap bar from the bathtub in the sink, please."
  vague: "Let's tidy up: the liquid soap goes on the toilet, and the soap I wash my hands with from the bathtub belongs in the sink."
subgoals:
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Toilet]
  - [Pick, SoapBar]
  - [Put, SoapBar, Sink]
targets: {SoapBottle: soapbottle_1, Toilet: toilet_1, SoapBar: soapbar_2, Sink: sink_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: soapbottle_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbottle_1],
              [PickupObject, soapbottle_1], [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: soapbottle_1, "on": toilet_1}
  - {object: soapbar_2, in: sink_1}
expert:  # one block per sub-goal
  # [Pick, SoapBottle]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Toilet]
  - [[GoToObject, toilet_1], [PutObject, toilet_1]]
  # [Pick, SoapBar]
  - [[GoToObject, soapbar_2], [PickupObject, soapbar_2]]
  # [Put, SoapBar, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
expert_steps: 39
notes: "Two placements (Pick SoapBottle; Put SoapBottle Toilet; Pick SoapBar; Put SoapBar Sink); before the ego starts the human shuts soapbottle_1 away in cabinet_1 (from drawer_1)."
