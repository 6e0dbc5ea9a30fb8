include: [_common.yaml]
id: gen_living_room_1_t3
ego: {position: [2.0, 3.5], heading_deg: 180}
human: {position: [4.25, 1.75], heading_deg: 90}
instructions:
  clear: "Open the cabinet, pick up the book, and put it in the cabinet; leave the cabinet open."
  medium: "Please put the book in the cabinet and leave the cabinet open."
  vague: "I'd like the book I was reading in the cabinet, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, Book]
  - [Put, Book, Cabinet]
targets: {Cabinet: cabinet_1, Book: book_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: book_1
    actions: [[GoToObject, book_1], [PickupObject, book_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: book_1, in: cabinet_1}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 42
notes: "Open and put in (Open Cabinet; Pick Book; Put Book Cabinet); after sub-goal 1 the human moves book_1 from sofa_1 to shelf_1."
