include: [_common.yaml]
id: bedroom_1_t3
ego: {position: [1.75, 0.75], heading_deg: 180}
human: {position: [3.75, 2.75], heading_deg: 90}
instructions:
  clear: "Pick up the pen and put it on the bed."
  medium: "Could you put the pen on the bed?"
  vague: "I can never find the thing I write with when I need it. It should live on the bed."
subgoals:
  - [Pick, Pen]
  - [Put, Pen, Bed]
targets: {Pen: pen_1, Bed: bed_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: pen_1
    actions: [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, pen_1], [PickupObject, pen_1],
              [GoToObject, box_1], [CloseObject, box_1], [GoToObject, desk_1], [PutObject, desk_1]]
    seen_in_expert_run: false
goal:
  - {object: pen_1, "on": bed_1}
expert:  # one block per sub-goal
  # [Pick, Pen]
  - [[GoToObject, pen_1], [PickupObject, pen_1]]
  # [Put, Pen, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
expert_steps: 16
notes: "Pick and place (Pick Pen; Put Pen Bed); before the ego starts the human shifts pen_1 a short way, from box_1 to desk_1."
