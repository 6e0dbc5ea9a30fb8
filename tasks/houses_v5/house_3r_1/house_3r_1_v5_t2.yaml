include: [_common.yaml]
id: house_3r_1_v5_t2
ego: {position: [2.0, 4.25], heading_deg: 90}
human: {position: [3.0, 7.0], heading_deg: 90}
instructions:
  clear: "Pick up the book and put it in the cabinet next to the refrigerator in the kitchen, then pick up the statue and keep holding it."
  medium: "Please set the book in the cabinet next to the fridge in the kitchen; after that, I'd like you to hold the statue."
  vague: "The book I was reading should be in the cabinet next to the refrigerator in the kitchen. After that I'll need a small sculpture, so please keep it in hand."
subgoals:
  - [Pick, Book]
  - [Put, Book, Cabinet]
  - [Pick, Statue]
targets: {Book: book_1, Cabinet: cabinet_2, Statue: statue_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: statue_1
    actions: [[GoToObject, statue_1], [PickupObject, statue_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: book_1, in: Cabinet}
  - {object: statue_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, Cabinet]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [PutObject, cabinet_2]]
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
expert_steps: 110
notes: "Place, then hold another (Pick Book; Put Book Cabinet; Pick Statue); after sub-goal 2 the human moves statue_1 from tvstand_1 to sidetable_1."
