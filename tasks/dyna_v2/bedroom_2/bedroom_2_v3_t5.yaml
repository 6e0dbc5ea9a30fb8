include: [_common.yaml]
id: bedroom_2_v3_t5
ego: {position: [3.0, 2.0], heading_deg: 0}
human: {position: [2.0, 3.25], heading_deg: 90}
instructions:
  clear: "Take the teddy bear and place it on the side table next to the shelf. After that, pick up the laptop and hold on to it."
  medium: "Could you put my teddy on the side table next to the shelf and then grab my laptop for me?"
  vague: "Once the stuffed bear is on the side table next to the shelf, could you hold on to something to work on for me?"
subgoals:
  - [Pick, TeddyBear]
  - [Put, TeddyBear, SideTable]
  - [Pick, Laptop]
targets: {TeddyBear: teddybear_1, SideTable: sidetable_1, Laptop: laptop_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: laptop_1
    actions: [[GoToObject, laptop_1], [PickupObject, laptop_1], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: false
goal:
  - {object: teddybear_1, "on": SideTable}
  - {object: laptop_1, held: true}
expert:  # one block per sub-goal
  # [Pick, TeddyBear]
  - [[GoToObject, teddybear_1], [PickupObject, teddybear_1]]
  # [Put, TeddyBear, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
expert_steps: 37
notes: "Place, then hold another (Pick TeddyBear; Put TeddyBear SideTable; Pick Laptop); after sub-goal 2 the human moves laptop_1 from desk_1 to sidetable_2."
