include: [_common.yaml]
id: kitchen_3_v3_t1
ego: {position: [3.75, 1.5], heading_deg: 180}
human: {position: [0.75, 1.25], heading_deg: 90}
instructions:
  clear: "Pick up the soap bottle and put it on the counter top next to the stove burner, then pick up the dish sponge and put it on the shelf."
  medium: "Could you put the soap bottle on the counter top next to the stove and the sponge on the shelf?"
  vague: "Things are all over the place in the kitchen. The liquid soap should be on the counter top next to the stove, and I'd like the thing I scrub dishes with on the shelf too."
subgoals:
  - [Pick, SoapBottle]
  - [Put, SoapBottle, CounterTop]
  - [Pick, DishSponge]
  - [Put, DishSponge, Shelf]
targets: {SoapBottle: soapbottle_1, CounterTop: countertop_4, DishSponge: dishsponge_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: soapbottle_1, "on": CounterTop}
  - {object: dishsponge_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, SoapBottle]
  - [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, CounterTop]
  - [[GoToObject, countertop_4], [PutObject, countertop_4]]
  # [Pick, DishSponge]
  - [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 51
notes: "Two placements (Pick SoapBottle; Put SoapBottle CounterTop; Pick DishSponge; Put DishSponge Shelf); before the ego starts the human moves soapbottle_1 from countertop_3 to shelf_1."
