include: [_common.yaml]
id: living_room_2_v3_t5
ego: {position: [5.75, 2.25], heading_deg: 180}
human: {position: [1.75, 5.0], heading_deg: 180}
instructions:
  clear: "Pick up the box and put it on the TV stand, then pick up the laptop and put it on the dresser."
  medium: "I need the box on the TV stand and my laptop on the dresser, please."
  vague: "Things are all over the place in the living room. The little storage box should be on the TV stand, and I'd like my computer on the dresser too."
subgoals:
  - [Pick, Box]
  - [Put, Box, TVStand]
  - [Pick, Laptop]
  - [Put, Laptop, Dresser]
targets: {Box: box_1, TVStand: tvstand_1, Laptop: laptop_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
    seen_in_expert_run: true
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: laptop_1
    actions: [[GoToObject, laptop_1], [PickupObject, laptop_1], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: true
goal:
  - {object: box_1, "on": tvstand_1}
  - {object: laptop_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 52
notes: "Two placements (Pick Box; Put Box TVStand; Pick Laptop; Put Laptop Dresser); before the ego starts the human moves box_1 from ottoman_1 to coffeetable_1; after sub-goal 1 the human moves laptop_1 from armchair_2 to shelf_2."
