include: [_common.yaml]
id: living_room_3_v3_t2
ego: {position: [0.5, 3.5], heading_deg: 90}
human: {position: [3.75, 1.25], heading_deg: 270}
instructions:
  clear: "Pick up the statue and put it on the shelf, then pick up the newspaper and put it on the dresser."
  medium: "Could you put the statue on the shelf and my newspaper on the dresser?"
  vague: "Let's tidy up: the little sculpture goes on the shelf, and today's paper belongs on the dresser."
subgoals:
  - [Pick, Statue]
  - [Put, Statue, Shelf]
  - [Pick, Newspaper]
  - [Put, Newspaper, Dresser]
targets: {Statue: statue_1, Shelf: shelf_1, Newspaper: newspaper_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: newspaper_1
    actions: [[GoToObject, newspaper_1], [PickupObject, newspaper_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: false
goal:
  - {object: statue_1, "on": shelf_1}
  - {object: newspaper_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 45
notes: "Two placements (Pick Statue; Put Statue Shelf; Pick Newspaper; Put Newspaper Dresser); after sub-goal 2 the human shifts newspaper_1 a short way, from coffeetable_1 to sofa_1."
