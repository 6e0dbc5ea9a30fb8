include: [_common.yaml]
id: house_6r_0_v5_t2
ego: {position: [2.0, 2.0], heading_deg: 180}
human: {position: [2.75, 8.25], heading_deg: 270}
instructions:
  clear: "Pick up the vase and put it on the coffee table, then pick up the pot and keep holding it."
  medium: "Please set the vase on the coffee table; after that, I'd like you to hold the pot."
  vague: "The flower vase should be on the coffee table. After that I'll need something to cook soup in, so please keep it in hand."
subgoals:
  - [Pick, Vase]
  - [Put, Vase, CoffeeTable]
  - [Pick, Pot]
targets: {Vase: vase_1, CoffeeTable: coffeetable_1, Pot: pot_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: pot_1
    actions: [[GoToObject, pot_1], [PickupObject, pot_1], [GoToObject, cabinet_2], [OpenObject, cabinet_2],
              [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: false
goal:
  - {object: vase_1, "on": coffeetable_1}
  - {object: pot_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
  # [Pick, Pot]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, pot_1], [PickupObject, pot_1]]
expert_steps: 54
notes: "Place, then hold another (Pick Vase; Put Vase CoffeeTable; Pick Pot); after sub-goal 2 the human shifts pot_1 a short way, from countertop_1 to cabinet_2."
