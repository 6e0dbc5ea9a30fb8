include: [_common.yaml]
id: gen_living_room_2_t2
ego: {position: [4.25, 1.0], heading_deg: 180}
human: {position: [4.0, 3.25], heading_deg: 90}
instructions:
  clear: "First pick up the book and place it on the TV stand. Next, pick up the laptop and place it on the sofa."
  medium: "I need my book on the TV stand and my laptop on the couch, please."
  vague: "Let's tidy up: the book I was reading goes on the TV stand, and my computer belongs on the sofa."
subgoals:
  - [Pick, Book]
  - [Put, Book, TVStand]
  - [Pick, Laptop]
  - [Put, Laptop, Sofa]
targets: {Book: book_1, TVStand: tvstand_1, Laptop: laptop_1, Sofa: sofa_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: closed_receptacle
    object: laptop_1
    actions: [[GoToObject, laptop_1], [PickupObject, laptop_1], [GoToObject, cabinet_1], [OpenObject, cabinet_1],
              [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: book_1, "on": tvstand_1}
  - {object: laptop_1, "on": sofa_1}
expert:  # one block per sub-goal
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
  # [Pick, Laptop]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Sofa]
  - [[GoToObject, sofa_1], [PutObject, sofa_1]]
expert_steps: 49
notes: "Two placements (Pick Book; Put Book TVStand; Pick Laptop; Put Laptop Sofa); after sub-goal 2 the human shuts laptop_1 away in cabinet_1 (from sidetable_1)."
