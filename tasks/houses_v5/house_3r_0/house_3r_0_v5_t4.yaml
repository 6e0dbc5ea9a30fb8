include: [_common.yaml]
id: house_3r_0_v5_t4
ego: {position: [1.5, 0.75], heading_deg: 0}
human: {position: [3.75, 9.75], heading_deg: 90}
instructions:
  clear: "Pick up the cup and put it in the cabinet next to the TV stand in the living room, then pick up the apple and put it on the side table next to the coffee table in the living room."
  medium: "I need the cup in the cabinet next to the TV stand in the living room and the apple on the side table next to the coffee table in the living room, please."
  vague: "Things are all over the place in the kitchen. My drinking cup should be in the cabinet next to the TV stand in the living room, and I'd like the fruit I bought on the side table next to the coffee table in the living room too."
subgoals:
  - [Pick, Cup]
  - [Put, Cup, Cabinet]
  - [Pick, Apple]
  - [Put, Apple, SideTable]
targets: {Cup: cup_1, Cabinet: cabinet_1, Apple: apple_1, SideTable: sidetable_2}
external_agent:
  - trigger: {at_step: 25}
    kind: near_original
    object: apple_1
    actions: [[GoToObject, apple_1], [PickupObject, apple_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: false
goal:
  - {object: cup_1, in: Cabinet}
  - {object: apple_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, Cup]
  - [[GoToObject, cup_1], [PickupObject, cup_1]]
  # [Put, Cup, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
  # [Pick, Apple]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, apple_1], [PickupObject, apple_1]]
  # [Put, Apple, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
expert_steps: 137
notes: "Two placements (Pick Cup; Put Cup Cabinet; Pick Apple; Put Apple SideTable); at ego step 25 the human shifts apple_1 a short way, from sink_1 to fridge_1."
