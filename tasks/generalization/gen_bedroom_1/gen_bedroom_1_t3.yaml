include: [_common.yaml]
id: gen_bedroom_1_t3
ego: {position: [1.5, 1.0], heading_deg: 270}
human: {position: [2.5, 2.0], heading_deg: 180}
instructions:
  clear: "Open the box. Then pick up the pen and put it inside the box. Finally, close the box."
  medium: "Can you put the pen away in the box and close it afterwards?"
  vague: "The thing I write with should be kept in the box, and please don't leave the box open."
subgoals:
  - [Open, Box]
  - [Pick, Pen]
  - [Put, Pen, Box]
  - [Close, Box]
targets: {Box: box_1, Pen: pen_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: pen_1
    actions: [[GoToObject, pen_1], [PickupObject, pen_1], [GoToObject, drawer_1], [OpenObject, drawer_1],
              [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: pen_1, in: box_1}
  - {object: box_1, open: false}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, Pen]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, pen_1], [PickupObject, pen_1]]
  # [Put, Pen, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
  # [Close, Box]
  - [[GoToObject, box_1], [CloseObject, box_1]]
expert_steps: 27
notes: "Open, put in, close (Open Box; Pick Pen; Put Pen Box; Close Box); after sub-goal 1 the human shuts pen_1 away in drawer_1 (from shelf_1)."
