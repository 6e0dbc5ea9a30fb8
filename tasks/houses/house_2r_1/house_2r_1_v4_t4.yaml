include: [_common.yaml]
id: house_2r_1_v4_t4
ego: {position: [4.0, 2.25], heading_deg: 270}
human: {position: [9.0, 3.0], heading_deg: 270}
instructions:
  clear: "First pick up the book and place it on the side table next to the sofa in the living room. Next, pick up the knife from the mug in the kitchen and place it on the dresser."
  medium: "I need the book on the side table next to the sofa in the living room and the knife from the mug in the kitchen on the dresser, please."
  vague: "Before I sit down, I'd like the book I was reading on the side table next to the couch in the living room and the sharp knife from the mug on the dresser."
subgoals:
  - [Pick, Book]
  - [Put, Book, SideTable]
  - [Pick, Knife]
  - [Put, Knife, Dresser]
targets: {Book: book_1, SideTable: sidetable_1, Knife: knife_2, Dresser: dresser_1}
external_agent:
  - trigger: {at_step: 20}
    kind: moved_receptacle
    object: knife_2
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: false
goal:
  - {object: book_1, "on": SideTable}
  - {object: knife_2, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, Knife]
  - [[GoToObject, knife_2], [PickupObject, knife_2]]
  # [Put, Knife, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 69
notes: "Two placements (Pick Book; Put Book SideTable; Pick Knife; Put Knife Dresser); at ego step 20 the human carries mug_1 (with knife_2) from coffeemachine_1 to shelf_2."
