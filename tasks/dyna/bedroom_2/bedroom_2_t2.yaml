include: [_common.yaml]
id: bedroom_2_t2
ego: {position: [3.75, 2.0], heading_deg: 270}
human: {position: [1.75, 3.25], heading_deg: 0}
instructions:
  clear: "First pick up the baseball bat and place it on the side table next to the bed. Next, pick up the laptop and place it on the shelf."
  medium: "I need my baseball bat on the side table next to the bed and my laptop on the shelf, please."
  vague: "Let's tidy up: the bat from the game goes on the side table next to the bed, and my computer belongs on the shelf."
subgoals:
  - [Pick, BaseballBat]
  - [Put, BaseballBat, SideTable]
  - [Pick, Laptop]
  - [Put, Laptop, Shelf]
targets: {BaseballBat: baseballbat_1, SideTable: sidetable_2, Laptop: laptop_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: laptop_1
    actions: [[GoToObject, laptop_1], [PickupObject, laptop_1], [GoToObject, bed_1], [PutObject, bed_1]]
    seen_in_expert_run: false
goal:
  - {object: baseballbat_1, "on": sidetable_2}
  - {object: laptop_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, BaseballBat]
  - [[GoToObject, baseballbat_1], [PickupObject, baseballbat_1]]
  # [Put, BaseballBat, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 33
notes: "Two placements (Pick BaseballBat; Put BaseballBat SideTable; Pick Laptop; Put Laptop Shelf); before the ego starts the human moves laptop_1 from desk_1 to bed_1."
