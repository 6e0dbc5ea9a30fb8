include: [_common.yaml]
id: bathroom_4_v3_t4
ego: {position: [3.75, 2.25], heading_deg: 180}
human: {position: [1.0, 3.0], heading_deg: 270}
instructions:
  clear: "Pick up the spray bottle from the bathtub and put it on the shelf, then pick up the tissue box and keep holding it."
  medium: "Could you put the spray from the bathtub on the shelf and then grab the tissue box for me?"
  vague: "The cleaning spray from the bathtub should be on the shelf. After that I'll need a box of tissues, so please keep it in hand."
subgoals:
  - [Pick, SprayBottle]
  - [Put, SprayBottle, Shelf]
  - [Pick, TissueBox]
targets: {SprayBottle: spraybottle_1, Shelf: shelf_1, TissueBox: tissuebox_1}
external_agent:
  - trigger: {at_step: 27}
    kind: other_carrier
    object: tissuebox_1
    actions: [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: spraybottle_1, "on": shelf_1}
  - {object: tissuebox_1, held: true}
expert:  # one block per sub-goal
  # [Pick, SprayBottle]
  - [[GoToObject, spraybottle_1], [PickupObject, spraybottle_1]]
  # [Put, SprayBottle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, TissueBox]
  - [[GoToObject, tissuebox_1], [PickupObject, tissuebox_1]]
expert_steps: 36
notes: "Place, then hold another (Pick SprayBottle; Put SprayBottle Shelf; Pick TissueBox); at ego step 27 the human moves tissuebox_1 from toilet_1 to countertop_1."
