include: [_common.yaml]
id: house_8r_2_v5_t3
ego: {position: [4.0, 1.25], heading_deg: 180}
human: {position: [2.5, 8.5], heading_deg: 90}
instructions:
  clear: "Open the refrigerator. Then pick up the apple and put it inside the refrigerator. Finally, close the refrigerator."
  medium: "Can you put the apple away in the fridge and close it afterwards?"
  vague: "The fruit I bought should be kept in the fridge, and please don't leave the fridge open."
subgoals:
  - [Open, Fridge]
  - [Pick, Apple]
  - [Put, Apple, Fridge]
  - [Close, Fridge]
targets: {Fridge: fridge_1, Apple: apple_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: apple_1
    actions: [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, apple_1], [PickupObject, apple_1],
              [GoToObject, microwave_1], [CloseObject, microwave_1], [GoToObject, sink_2], [PutObject, sink_2]]
    seen_in_expert_run: false
goal:
  - {object: apple_1, in: fridge_1}
  - {object: fridge_1, open: false}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Apple]
  - [[GoToObject, apple_1], [PickupObject, apple_1]]
  # [Put, Apple, Fridge]
  - [[GoToObject, fridge_1], [PutObject, fridge_1]]
  # [Close, Fridge]
  - [[GoToObject, fridge_1], [CloseObject, fridge_1]]
expert_steps: 156
notes: "Open, put in, close (Open Fridge; Pick Apple; Put Apple Fridge; Close Fridge); before the ego starts the human carries apple_1 from microwave_1 in the kitchen to sink_2 in the bathroom."
