include: [_common.yaml]
id: bedroom_2_t3
ego: {position: [3.25, 2.25], heading_deg: 90}
human: {position: [1.25, 3.0], heading_deg: 180}
instructions:
  clear: "Pick up the CD and put it on the desk, then pick up the teddy bear and keep holding it."
  medium: "Please set the CD on the desk; after that, I'd like you to hold my teddy."
  vague: "Once my music disc is on the desk, could you hold on to something cuddly for me?"
subgoals:
  - [Pick, CD]
  - [Put, CD, Desk]
  - [Pick, TeddyBear]
targets: {CD: cd_1, Desk: desk_1, TeddyBear: teddybear_1}
external_agent:
  - trigger: {at_step: 12}
    kind: near_original
    object: teddybear_1
    actions: [[GoToObject, teddybear_1], [PickupObject, teddybear_1], [GoToObject, bed_1], [PutObject, bed_1]]
    seen_in_expert_run: true
goal:
  - {object: cd_1, "on": desk_1}
  - {object: teddybear_1, held: true}
expert:  # one block per sub-goal
  # [Pick, CD]
  - [[GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
  # [Pick, TeddyBear]
  - [[GoToObject, teddybear_1], [PickupObject, teddybear_1]]
expert_steps: 15
notes: "Place, then hold another (Pick CD; Put CD Desk; Pick TeddyBear); at ego step 12 the human shifts teddybear_1 to another spot on bed_1."
