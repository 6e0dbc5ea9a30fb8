include: [_common.yaml]
id: house_8r_2_v5_t4
ego: {position: [3.0, 0.5], heading_deg: 270}
human: {position: [2.75, 8.5], heading_deg: 0}
instructions:
  clear: "Open the cabinet next to the stove burner in the kitchen, pick up the bowl, and put it in the cabinet; leave the cabinet open."
  medium: "Could you open the cabinet next to the stove in the kitchen and put the bowl inside? You can leave it open."
  vague: "I'd like the cereal bowl in the cabinet next to the stove in the kitchen, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, Bowl]
  - [Put, Bowl, Cabinet]
targets: {Cabinet: cabinet_2, Bowl: bowl_1}
external_agent:
  - trigger: {at_step: 12}
    kind: other_carrier
    object: bowl_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, bowl_1], [PickupObject, bowl_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: bowl_1, in: Cabinet}
  - {object: cabinet_2, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2]]
  # [Pick, Bowl]
  - [[GoToObject, bowl_1], [PickupObject, bowl_1]]
  # [Put, Bowl, Cabinet]
  - [[GoToObject, cabinet_2], [PutObject, cabinet_2]]
expert_steps: 57
notes: "Open and put in (Open Cabinet; Pick Bowl; Put Bowl Cabinet); at ego step 12 the human moves bowl_1 from fridge_1 to countertop_1."
