include: [_common.yaml]
id: house_4r_0_v4_t3
ego: {position: [5.5, 3.75], heading_deg: 0}
human: {position: [2.75, 10.0], heading_deg: 270}
instructions:
  clear: "Open the microwave, pick up the potato, put it in the refrigerator, and then close the microwave."
  medium: "Please take the potato from the microwave to the refrigerator, and close the microwave behind you."
  vague: "I don't want the potato for dinner in the microwave any more; it should be in the refrigerator. And don't leave the microwave open."
subgoals:
  - [Open, Microwave]
  - [Pick, Potato]
  - [Put, Potato, Fridge]
  - [Close, Microwave]
targets: {Potato: potato_1, Microwave: microwave_1, Fridge: fridge_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: potato_1
    actions: [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, potato_1], [PickupObject, potato_1],
              [GoToObject, microwave_1], [CloseObject, microwave_1], [GoToObject, sink_2], [PutObject, sink_2]]
    seen_in_expert_run: false
goal:
  - {object: potato_1, in: fridge_1}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Potato]
  - [[GoToObject, potato_1], [PickupObject, potato_1]]
  # [Put, Potato, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [PutObject, fridge_1]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 118
notes: "Take out of a closed receptacle, close it (Open Microwave; Pick Potato; Put Potato Fridge; Close Microwave); before the ego starts the human carries potato_1 from microwave_1 in the kitchen to sink_2 in the bathroom."
