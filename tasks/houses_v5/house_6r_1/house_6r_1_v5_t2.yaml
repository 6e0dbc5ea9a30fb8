include: [_common.yaml]
id: house_6r_1_v5_t2
ego: {position: [5.25, 1.5], heading_deg: 90}
human: {position: [1.75, 8.75], heading_deg: 180}
instructions:
  clear: "Open the cabinet next to the coffee machine in the kitchen. Then pick up the bowl and put it inside the cabinet. Finally, close the cabinet."
  medium: "Please store the bowl in the cabinet next to the coffee machine in the kitchen; you'll have to open it first, and shut it when you're done."
  vague: "The cereal bowl should be kept in the cabinet next to the coffee machine in the kitchen, and please don't leave the cabinet open."
subgoals:
  - [Open, Cabinet]
  - [Pick, Bowl]
  - [Put, Bowl, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_2, Bowl: bowl_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: bowl_1
    actions: [[GoToObject, bowl_1], [PickupObject, bowl_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: false
goal:
  - {object: bowl_1, in: Cabinet}
  - {object: cabinet_2, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Bowl]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, bowl_1], [PickupObject, bowl_1]]
  # [Put, Bowl, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_2], [CloseObject, cabinet_2]]
expert_steps: 47
notes: "Open, put in, close (Open Cabinet; Pick Bowl; Put Bowl Cabinet; Close Cabinet); after sub-goal 1 the human shuts bowl_1 away in fridge_1 (from countertop_1)."
