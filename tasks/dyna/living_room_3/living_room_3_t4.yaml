include: [_common.yaml]
id: living_room_3_t4
ego: {position: [1.25, 3.0], heading_deg: 0}
human: {position: [3.75, 0.75], heading_deg: 90}
instructions:
  clear: "Take the book and put it on the dresser."
  medium: "Would you mind bringing the book to the dresser?"
  vague: "Could you make sure there's something to read on the dresser?"
subgoals:
  - [Pick, Book]
  - [Put, Book, Dresser]
targets: {Book: book_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: book_1
    actions: [[GoToObject, book_1], [PickupObject, book_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: book_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 15
notes: "Pick and place (Pick Book; Put Book Dresser); before the ego starts the human shifts book_1 to another spot on shelf_1."
