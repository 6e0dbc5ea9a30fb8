include: [_common.yaml]
id: bedroom_3_v3_t2
ego: {position: [2.5, 2.0], heading_deg: 180}
human: {position: [4.5, 4.0], heading_deg: 180}
instructions:
  clear: "First pick up the teddy bear and place it on the desk. Next, pick up the pencil and place it in the box."
  medium: "I need the teddy on the desk and the pencil in the box, please."
  vague: "Before I sit down, I'd like the stuffed bear on the desk and the thing I sketch with in the box."
subgoals:
  - [Pick, TeddyBear]
  - [Put, TeddyBear, Desk]
  - [Pick, Pencil]
  - [Put, Pencil, Box]
targets: {TeddyBear: teddybear_1, Desk: desk_1, Pencil: pencil_1, Box: box_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: pencil_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, pencil_1], [PickupObject, pencil_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: teddybear_1, "on": desk_1}
  - {object: pencil_1, in: box_1}
expert:  # one block per sub-goal
  # [Pick, TeddyBear]
  - [[GoToObject, teddybear_1], [PickupObject, teddybear_1]]
  # [Put, TeddyBear, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
  # [Pick, Pencil]
  - [[GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
expert_steps: 47
notes: "Two placements (Pick TeddyBear; Put TeddyBear Desk; Pick Pencil; Put Pencil Box); after sub-goal 2 the human shifts pencil_1 a short way, from drawer_1 to sidetable_1."
