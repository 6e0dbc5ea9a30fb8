include: [_common.yaml]
id: bathroom_3_t5
ego: {position: [0.75, 1.0], heading_deg: 90}
human: {position: [2.25, 1.25], heading_deg: 270}
instructions:
  clear: "First pick up the tissue box and place it on the counter top. Next, pick up the spray bottle and place it in the bathtub."
  medium: "Could you put the tissue box on the counter top and the spray bottle in the bathtub?"
  vague: "Things are all over the place in the bathroom. The box of tissues should be on the counter top, and I'd like the cleaning spray in the bathtub too."
subgoals:
  - [Pick, TissueBox]
  - [Put, TissueBox, CounterTop]
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Bathtub]
targets: {TissueBox: tissuebox_1, CounterTop: countertop_1, SprayBottle: spraybottle_1, Bathtub: bathtub_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: spraybottle_1
    actions: [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: tissuebox_1, "on": countertop_1}
  - {object: spraybottle_1, in: bathtub_1}
expert:  # one block per sub-goal
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
  # [Put, TissueBox, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
expert_steps: 15
notes: "Two placements (Pick TissueBox; Put TissueBox CounterTop; Pick SprayBottle; Put SprayBottle Bathtub); before the ego starts the human moves spraybottle_1 from shelf_1 to countertop_1."
