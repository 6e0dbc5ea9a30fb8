include: [_common.yaml]
id: kitchen_2_v3_t1
ego: {position: [2.25, 2.5], heading_deg: 0}
human: {position: [5.75, 2.75], heading_deg: 0}
instructions:
  clear: "Pick up the tomato and put it in the pan, then pick up the cup and put it in the microwave."
  medium: "Could you put the tomato in the pan and the cup in the microwave?"
  vague: "Things are all over the place in the kitchen. The tomato for the salad should be in the pan, and I'd like my drinking cup in the microwave too."
subgoals:
  - [Pick, Tomato]
  - [Put, Tomato, Pan]
  - [Pick, Cup]
  - [Put, Cup, Microwave]
targets: {Tomato: tomato_1, Pan: pan_1, Cup: cup_1, Microwave: microwave_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: tomato_1
    actions: [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, tomato_1], [PickupObject, tomato_1],
              [GoToObject, fridge_1], [CloseObject, fridge_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: tomato_1, in: pan_1}
  - {object: cup_1, in: microwave_1}
expert:  # one block per sub-goal
  # [Pick, Tomato]
  - [[GoToObject, tomato_1], [PickupObject, tomato_1]]
  # [Put, Tomato, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Pick, Cup]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, cup_1], [PickupObject, cup_1]]
  # [Put, Cup, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [PutObject, microwave_1]]
expert_steps: 42
notes: "Two placements (Pick Tomato; Put Tomato Pan; Pick Cup; Put Cup Microwave); before the ego starts the human moves tomato_1 from fridge_1 to shelf_1."
