include: [_common.yaml]
id: bathroom_4_v3_t5
ego: {position: [3.75, 0.75], heading_deg: 0}
human: {position: [1.25, 2.25], heading_deg: 90}
instructions:
  clear: "First pick up the towel and place it in the bathtub. Next, pick up the tissue box and place it on the counter top."
  medium: "Could you put my towel in the bathtub and the tissue box on the counter top?"
  vague: "Before I sit down, I'd like the big towel for after a bath in the bathtub and the box of tissues on the counter top."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, TissueBox]
  - [Put, TissueBox, CounterTop]
targets: {Towel: towel_1, Bathtub: bathtub_1, TissueBox: tissuebox_1, CounterTop: countertop_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: tissuebox_1
    actions: [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: towel_1, in: bathtub_1}
  - {object: tissuebox_1, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 41
notes: "Two placements (Pick Towel; Put Towel Bathtub; Pick TissueBox; Put TissueBox CounterTop); after sub-goal 1 the human moves tissuebox_1 from toilet_1 to shelf_1."
