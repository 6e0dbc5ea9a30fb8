include: [_common.yaml]
id: bedroom_1_v3_t4
ego: {position: [2.0, 0.75], heading_deg: 90}
human: {position: [4.25, 3.0], heading_deg: 0}
instructions:
  clear: "Pick up the alarm clock and put it on the dresser, then pick up the pencil and put it on the bed."
  medium: "Could you put my alarm clock on the dresser and my pencil on the bed?"
  vague: "Before I sit down, I'd like the thing that wakes me up on the dresser and the thing I sketch with on the bed."
subgoals:
  - [Pick, AlarmClock]
  - [Put, AlarmClock, Dresser]
  - [Pick, Pencil]
  - [Put, Pencil, Bed]
targets: {AlarmClock: alarmclock_1, Dresser: dresser_1, Pencil: pencil_1, Bed: bed_1}
external_agent:
  - trigger: {at_step: 11}
    kind: moved_receptacle
    object: pencil_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: alarmclock_1, "on": dresser_1}
  - {object: pencil_1, "on": bed_1}
expert:  # one block per sub-goal
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, Pencil]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
expert_steps: 36
notes: "Two placements (Pick AlarmClock; Put AlarmClock Dresser; Pick Pencil; Put Pencil Bed); at ego step 11 the human carries box_1 (with pencil_1) from desk_1 to shelf_1."
