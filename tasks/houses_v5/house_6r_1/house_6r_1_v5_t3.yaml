include: [_common.yaml]
id: house_6r_1_v5_t3
ego: {position: [5.0, 1.75], heading_deg: 180}
human: {position: [1.75, 7.75], heading_deg: 180}
instructions:
  clear: "Open the cabinet next to the TV stand in the living room, then pick up the newspaper and put it in the cabinet. Leave the cabinet open."
  medium: "Please put the newspaper in the cabinet next to the TV stand in the living room and leave the cabinet open."
  vague: "Today's paper needs to go in the cabinet next to the TV stand in the living room; just leave the cabinet open afterwards."
subgoals:
  - [Open, Cabinet]
  - [Pick, Newspaper]
  - [Put, Newspaper, Cabinet]
targets: {Cabinet: cabinet_1, Newspaper: newspaper_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: newspaper_1
    actions: [[GoToObject, newspaper_1], [PickupObject, newspaper_1], [GoToObject, sidetable_4],
              [PutObject, sidetable_4]]
    seen_in_expert_run: true
goal:
  - {object: newspaper_1, in: Cabinet}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 169
notes: "Open and put in (Open Cabinet; Pick Newspaper; Put Newspaper Cabinet); before the ego starts the human carries newspaper_1 from sidetable_1 in the living room to sidetable_4 in the bedroom."
