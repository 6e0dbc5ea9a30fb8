include: [_common.yaml]
id: gen_bathroom_2_t2
ego: {position: [2.0, 0.75], heading_deg: 180}
human: {position: [1.0, 1.5], heading_deg: 180}
instructions:
  clear: "Pick up the towel from the towel holder and put it in the bathtub, then pick up the soap bar from the toilet and put it on the shelf."
  medium: "I need my towel from the towel rail in the bathtub and the soap bar from the toilet on the shelf, please."
  vague: "Things are all over the place in the bathroom. The big towel for after a bath from the towel holder should be in the bathtub, and I'd like the soap I wash my hands with from the toilet on the shelf too."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, SoapBar]
  - [Put, SoapBar, Shelf]
targets: {Towel: towel_1, Bathtub: bathtub_1, SoapBar: soapbar_2, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: soapbar_2
    actions: [[GoToObject, soapbar_2], [PickupObject, soapbar_2], [GoToObject, drawer_1], [OpenObject, drawer_1],
              [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: towel_1, in: bathtub_1}
  - {object: soapbar_2, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SoapBar]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, soapbar_2], [PickupObject, soapbar_2]]
  # [Put, SoapBar, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 20
notes: "Two placements (Pick Towel; Put Towel Bathtub; Pick SoapBar; Put SoapBar Shelf); after sub-goal 1 the human shuts soapbar_2 away in drawer_1 (from toilet_1)."
