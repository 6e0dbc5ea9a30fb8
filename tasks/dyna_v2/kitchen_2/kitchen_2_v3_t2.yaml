include: [_common.yaml]
id: kitchen_2_v3_t2
ego: {position: [2.0, 1.0], heading_deg: 270}
human: {position: [4.75, 2.5], heading_deg: 180}
instructions:
  clear: "Pick up the pot and put it in the cabinet next to the stove burner, then pick up the spatula and keep holding it."
  medium: "Could you put the pot in the cabinet next to the stove burner and then grab the spatula for me?"
  vague: "Once the soup pot is in the cabinet next to the stove burner, could you hold on to something to flip pancakes with for me?"
subgoals:
  - [Pick, Pot]
  - [Put, Pot, Cabinet]
  - [Pick, Spatula]
targets: {Pot: pot_1, Cabinet: cabinet_1, Spatula: spatula_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: spatula_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, spatula_1], [PickupObject, spatula_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, diningtable_1],
              [PutObject, diningtable_1]]
    seen_in_expert_run: false
goal:
  - {object: pot_1, in: Cabinet}
  - {object: spatula_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Pot]
  - [[GoToObject, pot_1], [PickupObject, pot_1]]
  # [Put, Pot, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Pick, Spatula]
  - [[GoToObject, spatula_1], [PickupObject, spatula_1]]
expert_steps: 44
notes: "Place, then hold another (Pick Pot; Put Pot Cabinet; Pick Spatula); after sub-goal 2 the human shifts spatula_1 a short way, from drawer_1 to diningtable_1."
