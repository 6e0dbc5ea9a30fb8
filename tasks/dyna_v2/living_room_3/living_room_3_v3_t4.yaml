include: [_common.yaml]
id: living_room_3_v3_t4
ego: {position: [1.5, 4.0], heading_deg: 270}
human: {position: [3.75, 1.75], heading_deg: 180}
instructions:
  clear: "Pick up the laptop and put it on the sofa, then pick up the CD and put it on the shelf."
  medium: "Please move the laptop to the couch, and after that the CD to the shelf."
  vague: "Before I sit down, I'd like my computer on the sofa and my music disc on the shelf."
subgoals:
  - [Pick, Laptop]
  - [Put, Laptop, Sofa]
  - [Pick, CD]
  - [Put, CD, Shelf]
targets: {Laptop: laptop_1, Sofa: sofa_1, CD: cd_1, Shelf: shelf_1}
external_agent:
  - trigger: {at_step: 14}
    kind: moved_receptacle
    object: cd_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: true
goal:
  - {object: laptop_1, "on": sofa_1}
  - {object: cd_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Sofa]
  - [[GoToObject, sofa_1], [PutObject, sofa_1]]
  # [Pick, CD]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 54
notes: "Two placements (Pick Laptop; Put Laptop Sofa; Pick CD; Put CD Shelf); at ego step 14 the human carries box_1 (with cd_1) from coffeetable_1 to tvstand_1."
