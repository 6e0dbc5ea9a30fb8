include: [_common.yaml]
id: gen_bedroom_2_t4
ego: {position: [4.5, 1.25], heading_deg: 0}
human: {position: [2.5, 2.25], heading_deg: 180}
instructions:
  clear: "Pick up the book and put it on the shelf, then pick up the alarm clock and put it on the dresser."
  medium: "Please move my book to the shelf, and after that my alarm clock to the dresser."
  vague: "Before I sit down, I'd like the book I was reading on the shelf and the thing that wakes me up on the dresser."
subgoals:
  - [Pick, Book]
  - [Put, Book, Shelf]
  - [Pick, AlarmClock]
  - [Put, AlarmClock, Dresser]
targets: {Book: book_1, Shelf: shelf_1, AlarmClock: alarmclock_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: alarmclock_1
    actions: [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: book_1, "on": shelf_1}
  - {object: alarmclock_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Book]
  - [[GoToObject, book_1], [PickupObject, book_1]]
  # [Put, Book, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 25
notes: "Two placements (Pick Book; Put Book Shelf; Pick AlarmClock; Put AlarmClock Dresser); after sub-goal 1 the human moves alarmclock_1 from desk_1 to sidetable_2."
