include: [_common.yaml]
id: house_3r_1_v5_t3
ego: {position: [1.75, 3.25], heading_deg: 0}
human: {position: [3.25, 7.25], heading_deg: 0}
instructions:
  clear: "Open the microwave and pick up the lettuce. Put it in the pot, then close the microwave."
  medium: "Could you get the lettuce out of the microwave, put it in the pot, and shut the microwave again?"
  vague: "I don't want the head of salad in the microwave any more; it should be in the pot. And don't leave the microwave open."
subgoals:
  - [Open, Microwave]
  - [Pick, Lettuce]
  - [Put, Lettuce, Pot]
  - [Close, Microwave]
targets: {Lettuce: lettuce_1, Microwave: microwave_1, Pot: pot_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: lettuce_1
    actions: [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, lettuce_1],
              [PickupObject, lettuce_1], [GoToObject, microwave_1], [CloseObject, microwave_1],
              [GoToObject, sidetable_5], [PutObject, sidetable_5]]
    seen_in_expert_run: false
goal:
  - {object: lettuce_1, in: pot_1}
  - {object: microwave_1, open: false}
expert:  # one block per sub-goal
  # [Open, Microwave]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1]]
  # [Pick, Lettuce]
  - [[GoToObject, lettuce_1], [PickupObject, lettuce_1]]
  # [Put, Lettuce, Pot]
  - [[GoToObject, pot_1], [PutObject, pot_1]]
  # [Close, Microwave]
  - [[GoToObject, microwave_1], [CloseObject, microwave_1]]
expert_steps: 155
notes: "Take out of a closed receptacle, close it (Open Microwave; Pick Lettuce; Put Lettuce Pot; Close Microwave); before the ego starts the human carries lettuce_1 from microwave_1 in the kitchen to sidetable_5 in the bedroom."
