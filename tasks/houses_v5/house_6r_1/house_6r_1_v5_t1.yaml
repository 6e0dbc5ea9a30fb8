include: [_common.yaml]
id: house_6r_1_v5_t1
ego: {position: [4.25, 1.25], heading_deg: 180}
human: {position: [1.75, 7.5], heading_deg: 270}
instructions:
  clear: "First pick up the bread and place it on the shelf next to the coffee machine in the kitchen. Next, pick up the mug and place it on the dresser next to the coffee table in the living room."
  medium: "Could you put the bread on the shelf next to the coffee machine in the kitchen and my mug on the dresser next to the coffee table in the living room?"
  vague: "Let's tidy up: the loaf goes on the shelf next to the coffee machine in the kitchen, and my coffee mug belongs on the dresser next to the coffee table in the living room."
subgoals:
  - [Pick, Bread]
  - [Put, Bread, Shelf]
  - [Pick, Mug]
  - [Put, Mug, Dresser]
targets: {Bread: bread_1, Shelf: shelf_2, Mug: mug_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: mug_1
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, dresser_2], [PutObject, dresser_2]]
    seen_in_expert_run: false
goal:
  - {object: bread_1, "on": Shelf}
  - {object: mug_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, Bread]
  - [[GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, Shelf]
  - [[GoToObject, shelf_2], [PutObject, shelf_2]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 188
notes: "Two placements (Pick Bread; Put Bread Shelf; Pick Mug; Put Mug Dresser); before the ego starts the human carries mug_1 from sink_1 in the kitchen to dresser_2 in the bedroom."
