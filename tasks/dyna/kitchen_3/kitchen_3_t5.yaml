include: [_common.yaml]
id: kitchen_3_t5
ego: {position: [2.5, 2.0], heading_deg: 0}
human: {position: [1.0, 0.75], heading_deg: 90}
instructions:
  clear: "Pick up the egg and put it on the counter top next to the stove burner, then pick up the soap bottle and put it on the shelf."
  medium: "I need the egg on the counter next to the stove burner and the soap bottle on the shelf, please."
  vague: "Things are all over the place in the kitchen. The egg for breakfast should be on the counter top next to the stove, and I'd like the liquid soap on the shelf too."
subgoals:
  - [Pick, Egg]
  - [Put, Egg, CounterTop]
  - [Pick, SoapBottle]
  - [Put, SoapBottle, Shelf]
targets: {Egg: egg_1, CounterTop: countertop_4, SoapBottle: soapbottle_1, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: soapbottle_1
    actions: [[GoToObject, soapbottle_1], [PickupObject, soapbottle_1], [GoToObject, cabinet_1],
              [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: egg_1, "on": countertop_4}
  - {object: soapbottle_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Egg]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, CounterTop]
  - [[GoToObject, countertop_4], [PutObject, countertop_4]]
  # [Pick, SoapBottle]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, soapbottle_1], [PickupObject, soapbottle_1]]
  # [Put, SoapBottle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 48
notes: "Two placements (Pick Egg; Put Egg CounterTop; Pick SoapBottle; Put SoapBottle Shelf); after sub-goal 1 the human shuts soapbottle_1 away in cabinet_1 (from countertop_3)."
