include: [_common.yaml]
id: kitchen_3_v3_t2
ego: {position: [2.75, 0.75], heading_deg: 90}
human: {position: [1.0, 0.75], heading_deg: 0}
instructions:
  clear: "Open the refrigerator, then pick up the cup and put it in the refrigerator. Leave the refrigerator open."
  medium: "Please put my cup in the fridge and leave the fridge open."
  vague: "My drinking cup needs to go in the refrigerator; just leave the refrigerator open afterwards."
subgoals:
  - [Open, Fridge]
  - [Pick, Cup]
  - [Put, Cup, Fridge]
targets: {Fridge: fridge_1, Cup: cup_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: cup_1
    actions: [[GoToObject, cup_1], [PickupObject, cup_1], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: cup_1, in: fridge_1}
  - {object: fridge_1, open: true}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Cup]
  - [[GoToObject, cup_1], [PickupObject, cup_1]]
  # [Put, Cup, Fridge]
  - [[GoToObject, fridge_1], [PutObject, fridge_1]]
expert_steps: 45
notes: "Open and put in (Open Fridge; Pick Cup; Put Cup Fridge); after sub-goal 1 the human shifts cup_1 a short way, from coffeemachine_1 to countertop_1."
