include: [_common.yaml]
id: house_3r_1_v5_t1
ego: {position: [1.5, 3.75], heading_deg: 0}
human: {position: [2.75, 8.0], heading_deg: 270}
instructions:
  clear: "Take the tomato and place it on the desk. After that, pick up the newspaper and hold on to it."
  medium: "Please set the tomato on the desk; after that, I'd like you to hold the newspaper."
  vague: "Once the tomato for the salad is on the desk, could you hold on to something with today's news for me?"
subgoals:
  - [Pick, Tomato]
  - [Put, Tomato, Desk]
  - [Pick, Newspaper]
targets: {Tomato: tomato_1, Desk: desk_1, Newspaper: newspaper_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: newspaper_1
    actions: [[GoToObject, newspaper_1], [PickupObject, newspaper_1], [GoToObject, dresser_2],
              [PutObject, dresser_2]]
    seen_in_expert_run: true
goal:
  - {object: tomato_1, "on": desk_1}
  - {object: newspaper_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Tomato]
  - [[GoToObject, tomato_1], [PickupObject, tomato_1]]
  # [Put, Tomato, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
expert_steps: 96
notes: "Place, then hold another (Pick Tomato; Put Tomato Desk; Pick Newspaper); before the ego starts the human carries newspaper_1 from dresser_1 in the living room to dresser_2 in the bedroom."
