include: [_common.yaml]
id: bathroom_3_t4
ego: {position: [0.5, 1.5], heading_deg: 270}
human: {position: [1.75, 1.75], heading_deg: 90}
instructions:
  clear: "First pick up the towel and place it in the bathtub. Next, pick up the spray bottle and place it on the counter top."
  medium: "Could you put the towel in the bathtub and the spray bottle on the counter?"
  vague: "Things are all over the place in the bathroom. The big towel for after a bath should be in the bathtub, and I'd like the cleaning spray on the counter top too."
subgoals:
  - [Pick, Towel]
  - [Put, Towel, Bathtub]
  - [Pick, SprayBottle]
  - [Put, SprayBottle, CounterTop]
targets: {Towel: towel_1, Bathtub: bathtub_1, SprayBottle: spraybottle_1, CounterTop: countertop_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: spraybottle_1
    actions: [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1], [GoToObject, shelf_1],
              [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: towel_1, in: bathtub_1}
  - {object: spraybottle_1, "on": countertop_1}
expert:  # one block per sub-goal
  # [Pick, Towel]
  - [[GoToObject, towel_1], [PickupObject, towel_1]]
  # [Put, Towel, Bathtub]
  - [[GoToObject, bathtub_1], [PutObject, bathtub_1]]
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
expert_steps: 16
notes: "Two placements (Pick Towel; Put Towel Bathtub; Pick SprayBottle; Put SprayBottle CounterTop); after sub-goal 2 the human shifts spraybottle_1 to another spot on shelf_1."
