include: [_common.yaml]
id: bedroom_3_t2
ego: {position: [2.75, 2.5], heading_deg: 270}
human: {position: [4.5, 3.75], heading_deg: 180}
instructions:
  clear: "First pick up the teddy bear and place it on the bed. Next, pick up the pencil and place it on the armchair."
  medium: "I need my teddy on the bed and my pencil on the armchair, please."
  vague: "Things are all over the place in the bedroom. The stuffed bear should be on the bed, and I'd like the thing I sketch with on the armchair too."
subgoals:
  - [Pick, TeddyBear]
  - [Put, TeddyBear, Bed]
  - [Pick, Pencil]
  - [Put, Pencil, ArmChair]
targets: {TeddyBear: teddybear_1, Bed: bed_1, Pencil: pencil_1, ArmChair: armchair_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: pencil_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, pencil_1], [PickupObject, pencil_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, chair_1], [PutObject, chair_1]]
    seen_in_expert_run: true
goal:
  - {object: teddybear_1, "on": bed_1}
  - {object: pencil_1, "on": armchair_1}
expert:  # one block per sub-goal
  # [Pick, TeddyBear]
  - [[GoToObject, teddybear_1], [PickupObject, teddybear_1]]
  # [Put, TeddyBear, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
  # [Pick, Pencil]
  - [[GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, ArmChair]
  - [[GoToObject, armchair_1], [PutObject, armchair_1]]
expert_steps: 31
notes: "Two placements (Pick TeddyBear; Put TeddyBear Bed; Pick Pencil; Put Pencil ArmChair); after sub-goal 2 the human moves pencil_1 from drawer_1 to chair_1."
