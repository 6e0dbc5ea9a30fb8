include: [_common.yaml]
id: house_2r_1_v5_t3
ego: {position: [4.5, 2.25], heading_deg: 270}
human: {position: [9.25, 2.75], heading_deg: 270}
instructions:
  clear: "Open the box, pick up the CD, put it in the box, and close the box."
  medium: "Please store the CD in the box; you'll have to open it first, and shut it when you're done."
  vague: "My music disc should be kept in the box, and please don't leave the box open."
subgoals:
  - [Open, Box]
  - [Pick, CD]
  - [Put, CD, Box]
  - [Close, Box]
targets: {Box: box_1, CD: cd_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: cd_1
    actions: [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, cd_1], [PickupObject, cd_1],
              [GoToObject, cabinet_1], [CloseObject, cabinet_1], [GoToObject, diningtable_1],
              [PutObject, diningtable_1]]
    seen_in_expert_run: false
goal:
  - {object: cd_1, in: box_1}
  - {object: box_1, open: false}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, CD]
  - [[GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
  # [Close, Box]
  - [[GoToObject, box_1], [CloseObject, box_1]]
expert_steps: 55
notes: "Open, put in, close (Open Box; Pick CD; Put CD Box; Close Box); before the ego starts the human carries cd_1 from cabinet_1 in the living room to diningtable_1 in the kitchen."
