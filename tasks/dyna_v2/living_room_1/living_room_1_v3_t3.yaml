include: [_common.yaml]
id: living_room_1_v3_t3
ego: {position: [1.75, 1.0], heading_deg: 180}
human: {position: [4.5, 2.0], heading_deg: 0}
instructions:
  clear: "First pick up the cell phone and place it on the dresser. Next, pick up the book and place it on the TV stand."
  medium: "Could you put my phone on the dresser and my book on the TV stand?"
  vague: "Before I sit down, I'd like my phone on the dresser and the book I was reading on the TV stand."
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, Dresser]
  - [Pick, Book]
  - [Put, Book, TVStand]
targets: {CellPhone: cellphone_1, Dresser: dresser_1, Book: book_1, TVStand: tvstand_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: cellphone_1, "on": dresser_1}
  - {object: book_1, "on": tvstand_1}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
expert_steps: 38
notes: "Two placements (Pick CellPhone; Put CellPhone Dresser; Pick Book; Put Book TVStand); before the ego starts the human shuts cellphone_1 away in box_1 (from ottoman_1)."
