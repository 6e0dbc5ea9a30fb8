include: [_common.yaml]
id: bedroom_1_v3_t2
ego: {position: [2.25, 2.0], heading_deg: 180}
human: {position: [3.5, 3.75], heading_deg: 180}
instructions:
  clear: "Pick up the laptop and put it on the shelf, then pick up the teddy bear and put it on the desk."
  medium: "Could you put the laptop on the shelf and the teddy on the desk?"
  vague: "Before I sit down, I'd like my computer on the shelf and the stuffed bear on the desk."
subgoals:
  - [Pick, Laptop]
  - [Put, Laptop, Shelf]
  - [Pick, TeddyBear]
  - [Put, TeddyBear, Desk]
targets: {Laptop: laptop_1, Shelf: shelf_1, TeddyBear: teddybear_1, Desk: desk_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: teddybear_1
    actions: [[GoToObject, teddybear_1], [PickupObject, teddybear_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: false
goal:
  - {object: laptop_1, "on": shelf_1}
  - {object: teddybear_1, "on": desk_1}
expert:  # one block per sub-goal
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, TeddyBear]
  - [[GoToObject, teddybear_1], [PickupObject, teddybear_1]]
  # [Put, TeddyBear, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
expert_steps: 49
notes: "Two placements (Pick Laptop; Put Laptop Shelf; Pick TeddyBear; Put TeddyBear Desk); after sub-goal 2 the human shifts teddybear_1 a short way, from bed_1 to sidetable_2."
