include: [_common.yaml]
id: living_room_1_t4
ego: {position: [1.5, 1.5], heading_deg: 90}
human: {position: [4.5, 2.0], heading_deg: 270}
instructions:
  clear: "Pick up the book and put it on the dresser, then pick up the vase and put it on the shelf."
  medium: "I need the book on the dresser and the vase on the shelf, please."
  vague: "Before I sit down, I'd like the book I was reading on the dresser and the flower vase on the shelf."
subgoals:
  - [Pick, Book]
  - [Put, Book, Dresser]
  - [Pick, Vase]
  - [Put, Vase, Shelf]
targets: {Book: book_1, Dresser: dresser_1, Vase: vase_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: book_1
    actions: [[GoToObject, book_1], [PickupObject, book_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: book_1, "on": dresser_1}
  - {object: vase_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 17
notes: "Two placements (Pick Book; Put Book Dresser; Pick Vase; Put Vase Shelf); before the ego starts the human shifts book_1 to another spot on shelf_1."
