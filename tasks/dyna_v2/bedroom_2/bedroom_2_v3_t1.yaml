include: [_common.yaml]
id: bedroom_2_v3_t1
ego: {position: [3.0, 1.5], heading_deg: 0}
human: {position: [1.75, 3.0], heading_deg: 180}
instructions:
  clear: "Pick up the box and put it on the side table next to the shelf, then pick up the alarm clock and put it on the dresser."
  medium: "Please move the box to the side table next to the shelf, and after that the alarm clock to the dresser."
  vague: "Let's tidy up: the little storage box goes on the side table next to the shelf, and the thing that wakes me up belongs on the dresser."
subgoals:
  - [Pick, Box]
  - [Put, Box, SideTable]
  - [Pick, AlarmClock]
  - [Put, AlarmClock, Dresser]
targets: {Box: box_1, SideTable: sidetable_1, AlarmClock: alarmclock_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: alarmclock_1
    actions: [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: false
goal:
  - {object: box_1, "on": SideTable}
  - {object: alarmclock_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 43
notes: "Two placements (Pick Box; Put Box SideTable; Pick AlarmClock; Put AlarmClock Dresser); before the ego starts the human moves alarmclock_1 from sidetable_1 to sidetable_2."
