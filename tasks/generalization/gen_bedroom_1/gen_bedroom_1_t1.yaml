include: [_common.yaml]
id: gen_bedroom_1_t1
ego: {position: [1.5, 1.0], heading_deg: 270}
human: {position: [3.5, 2.0], heading_deg: 0}
instructions:
  clear: "Pick up the book and put it on the bed, then pick up the pencil and put it on the dresser."
  medium: "Please move the book to the bed, and after that the pencil to the dresser."
  vague: "Things are all over the place in the bedroom. The book I was reading should be on the bed, and I'd like the thing I sketch with on the dresser too."
subgoals:
  - [Pick, Book]
  - [Put, Book, Bed]
  - [Pick, Pencil]
  - [Put, Pencil, Dresser]
targets: {Book: book_1, Bed: bed_1, Pencil: pencil_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: pencil_1
    actions: [[GoToObject, pencil_1], [PickupObject, pencil_1], [GoToObject, armchair_1], [PutObject, armchair_1]]
    seen_in_expert_run: true
goal:
  - {object: book_1, "on": bed_1}
  - {object: pencil_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
  # [Pick, Pencil]
  - [[GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 45
notes: "Two placements (Pick Book; Put Book Bed; Pick Pencil; Put Pencil Dresser); after sub-goal 1 the human moves pencil_1 from sidetable_2 to armchair_1."
