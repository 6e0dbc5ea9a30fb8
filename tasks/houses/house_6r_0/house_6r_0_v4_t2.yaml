include: [_common.yaml]
id: house_6r_0_v4_t2
ego: {position: [2.25, 2.0], heading_deg: 270}
human: {position: [3.0, 8.25], heading_deg: 180}
instructions:
  clear: "First pick up the apple and place it on the shelf next to the ottoman in the living room. Next, pick up the statue and place it on the dresser next to the house plant in the living room."
  medium: "I need the apple on the shelf next to the ottoman in the living room and the statue on the dresser next to the house plant in the living room, please."
  vague: "Let's tidy up: the fruit I bought goes on the shelf next to the ottoman in the living room, and the little sculpture belongs on the dresser next to the house plant in the living room."
subgoals:
  - [Pick, Apple]
  - [Put, Apple, Shelf]
  - [Pick, Statue]
  - [Put, Statue, Dresser]
targets: {Apple: apple_1, Shelf: shelf_1, Statue: statue_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: statue_1
    actions: [[GoToObject, statue_1], [PickupObject, statue_1], [GoToObject, coffeetable_1],
              [PutObject, coffeetable_1]]
    seen_in_expert_run: true
goal:
  - {object: apple_1, "on": Shelf}
  - {object: statue_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, Apple]
  - [[GoToObject, apple_1], [PickupObject, apple_1]]
  # [Put, Apple, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 91
notes: "Two placements (Pick Apple; Put Apple Shelf; Pick Statue; Put Statue Dresser); after sub-goal 2 the human shifts statue_1 a short way, from sidetable_2 to coffeetable_1."
