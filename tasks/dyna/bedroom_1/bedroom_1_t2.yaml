include: [_common.yaml]
id: bedroom_1_t2
ego: {position: [1.25, 1.5], heading_deg: 90}
human: {position: [3.0, 3.25], heading_deg: 180}
instructions:
  clear: "Pick up the box and put it on the shelf, then pick up the laptop and put it on the chair."
  medium: "Could you put the box on the shelf and my laptop on the chair?"
  vague: "Let's tidy up: the little storage box goes on the shelf, and my computer belongs on the chair."
subgoals:
  - [Pick, Box]
  - [Put, Box, Shelf]
  - [Pick, Laptop]
  - [Put, Laptop, Chair]
targets: {Box: box_1, Shelf: shelf_1, Laptop: laptop_1, Chair: chair_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: box_1, "on": shelf_1}
  - {object: laptop_1, "on": chair_1}
expert:  # one block per sub-goal
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Chair]
  - [[GoToObject, chair_1], [PutObject, chair_1]]
expert_steps: 42
notes: "Two placements (Pick Box; Put Box Shelf; Pick Laptop; Put Laptop Chair); before the ego starts the human moves box_1 from desk_1 to sidetable_1."
