include: [_common.yaml]
id: house_8r_1_v4_t4
ego: {position: [4.5, 1.5], heading_deg: 180}
human: {position: [2.25, 6.0], heading_deg: 90}
instructions:
  clear: "Pick up the apple and put it on the coffee table, then pick up the spatula and put it in the sink next to the dining table in the kitchen."
  medium: "I need the apple on the coffee table and the spatula in the sink next to the dining table in the kitchen, please."
  vague: "Let's tidy up: the fruit I bought goes on the coffee table, and the pancake flipper belongs in the sink next to the dining table in the kitchen."
subgoals:
  - [Pick, Apple]
  - [Put, Apple, CoffeeTable]
  - [Pick, Spatula]
  - [Put, Spatula, Sink]
targets: {Apple: apple_1, CoffeeTable: coffeetable_1, Spatula: spatula_1, Sink: sink_1}
external_agent:
  - trigger: {at_step: 25}
    kind: moved_receptacle
    object: spatula_1
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, diningtable_1], [PutObject, diningtable_1]]
    seen_in_expert_run: true
goal:
  - {object: apple_1, "on": coffeetable_1}
  - {object: spatula_1, in: Sink}
expert:  # one block per sub-goal
  # [Pick, Apple]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, apple_1], [PickupObject, apple_1]]
  # [Put, Apple, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
  # [Pick, Spatula]
  - [[GoToObject, spatula_1], [PickupObject, spatula_1]]
  # [Put, Spatula, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
expert_steps: 86
notes: "Two placements (Pick Apple; Put Apple CoffeeTable; Pick Spatula; Put Spatula Sink); at ego step 25 the human carries mug_1 (with spatula_1) from countertop_1 to diningtable_1."
