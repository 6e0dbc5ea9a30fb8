include: [_common.yaml]
id: bedroom_1_v3_t1
ego: {position: [2.25, 1.25], heading_deg: 0}
human: {position: [3.25, 2.5], heading_deg: 90}
instructions:
  clear: "Pick up the alarm clock and put it on the desk, then pick up the cloth and put it on the shelf."
  medium: "Could you put my alarm clock on the desk and the cloth on the shelf?"
  vague: "Things are all over the place in the bedroom. The thing that wakes me up should be on the desk, and I'd like the cleaning rag on the shelf too."
subgoals:
  - [Pick, AlarmClock]
  - [Put, AlarmClock, Desk]
  - [Pick, Cloth]
  - [Put, Cloth, Shelf]
targets: {AlarmClock: alarmclock_1, Desk: desk_1, Cloth: cloth_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: alarmclock_1
    actions: [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: alarmclock_1, "on": desk_1}
  - {object: cloth_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
  # [Pick, Cloth]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 39
notes: "Two placements (Pick AlarmClock; Put AlarmClock Desk; Pick Cloth; Put Cloth Shelf); before the ego starts the human moves alarmclock_1 from sidetable_1 to sidetable_2."
