include: [_common.yaml]
id: house_3_v3_t3
ego: {position: [2.25, 2.75], heading_deg: 180}
human: {position: [6.75, 1.75], heading_deg: 180}
instructions:
  clear: "Take the alarm clock and place it on the side table next to the shelf in the bedroom. After that, pick up the cell phone and hold on to it."
  medium: "Could you put my alarm clock on the side table next to the shelf in the bedroom and then grab my phone for me?"
  vague: "The thing that wakes me up should be on the side table next to the shelf in the bedroom. After that I'll need something to make calls with, so please keep it in hand."
subgoals:
  - [Pick, AlarmClock]
  - [Put, AlarmClock, SideTable]
  - [Pick, CellPhone]
targets: {AlarmClock: alarmclock_1, SideTable: sidetable_4, CellPhone: cellphone_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, chair_2], [PutObject, chair_2]]
    seen_in_expert_run: false
goal:
  - {object: alarmclock_1, "on": SideTable}
  - {object: cellphone_1, held: true}
expert:  # one block per sub-goal
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, SideTable]
  - [[GoToObject, sidetable_4], [PutObject, sidetable_4]]
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
expert_steps: 153
notes: "Place, then hold another (Pick AlarmClock; Put AlarmClock SideTable; Pick CellPhone); before the ego starts the human carries cellphone_1 from sidetable_4 in the bedroom to chair_2 in the kitchen."
