include: [_common.yaml]
id: bedroom_1_v3_t4
ego: {position: [1.75, 1.25], heading_deg: 270}
human: {position: [4.25, 3.0], heading_deg: 90}
instructions:
  clear: "Pick up the alarm clock and put it on the shelf, then pick up the pencil and put it on the dresser."
  medium: "Please move my alarm clock to the shelf, and after that my pencil to the dresser."
  vague: "Before I sit down, I'd like the thing that wakes me up on the shelf and the thing I sketch with on the dresser."
subgoals:
  - [Pick, AlarmClock]
  - [Put, AlarmClock, Shelf]
  - [Pick, Pencil]
  - [Put, Pencil, Dresser]
targets: {AlarmClock: alarmclock_1, Shelf: shelf_1, Pencil: pencil_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: alarmclock_1
    actions: [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: false
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: pencil_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: alarmclock_1, "on": shelf_1}
  - {object: pencil_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Pencil]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 56
notes: "Two placements (Pick AlarmClock; Put AlarmClock Shelf; Pick Pencil; Put Pencil Dresser); before the ego starts the human moves alarmclock_1 from sidetable_1 to sidetable_2; after sub-goal 2 the human carries box_1 (with pencil_1) from desk_1 to sidetable_1."
