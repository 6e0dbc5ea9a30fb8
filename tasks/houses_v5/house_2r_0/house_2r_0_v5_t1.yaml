include: [_common.yaml]
id: house_2r_0_v5_t1
ego: {position: [1.0, 1.0], heading_deg: 90}
human: {position: [11.25, 2.25], heading_deg: 180}
instructions:
  clear: "Pick up the egg and put it on the dining table, then pick up the book and put it on the counter top next to the sink in the kitchen."
  medium: "I need the egg on the dining table and the book on the counter top next to the sink in the kitchen, please."
  vague: "Things are all over the place in the kitchen. The egg for breakfast should be on the dining table, and I'd like the book I was reading on the counter next to the sink in the kitchen too."
subgoals:
  - [Pick, Egg]
  - [Put, Egg, DiningTable]
  - [Pick, Book]
  - [Put, Book, CounterTop]
targets: {Egg: egg_1, DiningTable: diningtable_1, Book: book_1, CounterTop: countertop_3}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: book_1
    actions: [[GoToObject, book_1], [PickupObject, book_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: false
goal:
  - {object: egg_1, "on": diningtable_1}
  - {object: book_1, "on": CounterTop}
expert:  # one block per sub-goal
  # [Pick, Egg]
  - [[GoToObject, egg_1], [PickupObject, egg_1]]
  # [Put, Egg, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, CounterTop]
  - [[GoToObject, countertop_3], [PutObject, countertop_3]]
expert_steps: 62
notes: "Two placements (Pick Egg; Put Egg DiningTable; Pick Book; Put Book CounterTop); before the ego starts the human carries book_1 from tvstand_1 in the living room to countertop_2 in the kitchen."
