include: [_common.yaml]
id: house_8r_0_v5_t1
ego: {position: [1.0, 1.5], heading_deg: 270}
human: {position: [3.5, 7.25], heading_deg: 270}
instructions:
  clear: "Open the refrigerator, then pick up the tomato and put it in the refrigerator. Leave the refrigerator open."
  medium: "Could you open the refrigerator and put the tomato inside? You can leave it open."
  vague: "The tomato for the salad needs to go in the fridge; just leave the refrigerator open afterwards."
subgoals:
  - [Open, Fridge]
  - [Pick, Tomato]
  - [Put, Tomato, Fridge]
targets: {Fridge: fridge_1, Tomato: tomato_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: tomato_1
    actions: [[GoToObject, tomato_1], [PickupObject, tomato_1], [GoToObject, shelf_7], [PutObject, shelf_7]]
    seen_in_expert_run: false
goal:
  - {object: tomato_1, in: fridge_1}
  - {object: fridge_1, open: true}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Tomato]
  - [[GoToObject, tomato_1], [PickupObject, tomato_1]]
  # [Put, Tomato, Fridge]
  - [[GoToObject, fridge_1], [PutObject, fridge_1]]
expert_steps: 280
notes: "Open and put in (Open Fridge; Pick Tomato; Put Tomato Fridge); before the ego starts the human carries tomato_1 from sink_1 in the kitchen to shelf_7 in the bedroom."
