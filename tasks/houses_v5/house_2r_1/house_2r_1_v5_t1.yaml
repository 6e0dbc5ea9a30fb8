include: [_common.yaml]
id: house_2r_1_v5_t1
ego: {position: [5.0, 2.0], heading_deg: 180}
human: {position: [9.25, 4.0], heading_deg: 270}
instructions:
  clear: "Open the cabinet next to the TV stand in the living room, pick up the newspaper, put it in the cabinet, and close the cabinet."
  medium: "Please store my newspaper in the cabinet next to the TV stand in the living room; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put today's paper away in the cabinet next to the TV stand in the living room; make sure it's shut afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, Newspaper]
  - [Put, Newspaper, Cabinet]
  - [Close, Cabinet]
targets: {Cabinet: cabinet_1, Newspaper: newspaper_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: newspaper_1
    actions: [[GoToObject, newspaper_1], [PickupObject, newspaper_1], [GoToObject, diningtable_1],
              [PutObject, diningtable_1]]
    seen_in_expert_run: true
goal:
  - {object: newspaper_1, in: Cabinet}
  - {object: cabinet_1, open: false}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
  # [Close, Cabinet]
  - [[GoToObject, cabinet_1], [CloseObject, cabinet_1]]
expert_steps: 68
notes: "Open, put in, close (Open Cabinet; Pick Newspaper; Put Newspaper Cabinet; Close Cabinet); before the ego starts the human carries newspaper_1 from tvstand_1 in the living room to diningtable_1 in the kitchen."
