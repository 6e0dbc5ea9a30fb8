include: [_common.yaml]
id: kitchen_2_v3_t3
ego: {position: [1.5, 2.0], heading_deg: 90}
human: {position: [4.5, 2.75], heading_deg: 90}
instructions:
  clear: "First pick up the potato and place it in the pot. Next, pick up the tomato and place it in the pan."
  medium: "Could you put the potato in the pot and the tomato in the pan?"
  vague: "Before I sit down, I'd like the potato for dinner in the pot and the tomato for the salad in the pan."
subgoals:
  - [Pick, Potato]
  - [Put, Potato, Pot]
  - [Pick, Tomato]
  - [Put, Tomato, Pan]
targets: {Potato: potato_1, Pot: pot_1, Tomato: tomato_1, Pan: pan_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: potato_1
    actions: [[GoToObject, potato_1], [PickupObject, potato_1], [GoToObject, microwave_1], [OpenObject, microwave_1],
              [PutObject, microwave_1], [CloseObject, microwave_1]]
    seen_in_expert_run: false
goal:
  - {object: potato_1, in: pot_1}
  - {object: tomato_1, in: pan_1}
expert:  # one block per sub-goal
  # [Pick, Potato]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, potato_1], [PickupObject, potato_1]]
  # [Put, Potato, Pot]
  - [[GoToObject, pot_1], [PutObject, pot_1]]
  # [Pick, Tomato]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, tomato_1], [PickupObject, tomato_1]]
  # [Put, Tomato, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
expert_steps: 38
notes: "Two placements (Pick Potato; Put Potato Pot; Pick Tomato; Put Tomato Pan); before the ego starts the human shuts potato_1 away in microwave_1 (from sink_1)."
