include: [_common.yaml]
id: house_6r_1_v4_t2
ego: {position: [5.0, 1.5], heading_deg: 0}
human: {position: [1.0, 8.25], heading_deg: 180}
instructions:
  clear: "Open the refrigerator, then pick up the potato and put it in the refrigerator. Leave the refrigerator open."
  medium: "Could you open the fridge and put the potato inside? You can leave it open."
  vague: "The potato for dinner needs to go in the refrigerator; just leave the fridge open afterwards."
subgoals:
  - [Open, Fridge]
  - [Pick, Potato]
  - [Put, Potato, Fridge]
targets: {Fridge: fridge_1, Potato: potato_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: potato_1
    actions: [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, potato_1], [PickupObject, potato_1],
              [GoToObject, microwave_1], [CloseObject, microwave_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: potato_1, in: fridge_1}
  - {object: fridge_1, open: true}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Potato]
  - [[GoToObject, potato_1], [PickupObject, potato_1]]
  # [Put, Potato, Fridge]
  - [[GoToObject, fridge_1], [PutObject, fridge_1]]
expert_steps: 58
notes: "Open and put in (Open Fridge; Pick Potato; Put Potato Fridge); after sub-goal 1 the human shifts potato_1 a short way, from microwave_1 to countertop_1."
