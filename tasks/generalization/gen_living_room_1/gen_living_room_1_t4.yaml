include: [_common.yaml]
id: gen_living_room_1_t4
ego: {position: [1.5, 3.75], heading_deg: 90}
human: {position: [4.25, 1.25], heading_deg: 90}
instructions:
  clear: "Open the box, pick up the CD, put it in the box, and close the box."
  medium: "Please store the CD in the box; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put my music disc away in the box; make sure it's shut afterwards."
subgoals:
  - [Open, Box]
  - [Pick, CD]
  - [Put, CD, Box]
  - [Close, Box]
targets: {Box: box_1, CD: cd_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: cd_1
    actions: [[GoToObject, cd_1], [PickupObject, cd_1], [GoToObject, cabinet_1], [OpenObject, cabinet_1],
              [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: cd_1, in: box_1}
  - {object: box_1, open: false}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, CD]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
  # [Close, Box]
  - [[GoToObject, box_1], [CloseObject, box_1]]
expert_steps: 30
notes: "Open, put in, close (Open Box; Pick CD; Put CD Box; Close Box); after sub-goal 1 the human shuts cd_1 away in cabinet_1 (from armchair_1)."
