include: [_common.yaml]
id: bedroom_1_v3_t3
ego: {position: [1.0, 1.5], heading_deg: 90}
human: {position: [3.0, 2.75], heading_deg: 0}
instructions:
  clear: "Pick up the laptop and put it on the bed, then pick up the alarm clock and put it on the shelf."
  medium: "I need the laptop on the bed and the alarm clock on the shelf, please."
  vague: "Things are all over the place in the bedroom. My computer should be on the bed, and I'd like the thing that wakes me up on the shelf too."
subgoals:
  - [Pick, Laptop]
  - [Put, Laptop, Bed]
  - [Pick, AlarmClock]
  - [Put, AlarmClock, Shelf]
targets: {Laptop: laptop_1, Bed: bed_1, AlarmClock: alarmclock_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: alarmclock_1
    actions: [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: laptop_1, "on": bed_1}
  - {object: alarmclock_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 36
notes: "Two placements (Pick Laptop; Put Laptop Bed; Pick AlarmClock; Put AlarmClock Shelf); before the ego starts the human moves alarmclock_1 from sidetable_1 to sidetable_2."
