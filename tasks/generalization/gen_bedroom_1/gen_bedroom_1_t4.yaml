include: [_common.yaml]
id: gen_bedroom_1_t4
ego: {position: [2.5, 1.0], heading_deg: 270}
human: {position: [3.5, 2.25], heading_deg: 180}
instructions:
  clear: "Take the alarm clock and place it on the desk. After that, pick up the cloth and hold on to it."
  medium: "Could you put the alarm clock on the desk and then grab the cloth for me?"
  vague: "The thing that wakes me up should be on the desk. After that I'll need a rag for wiping, so please keep it in hand."
subgoals:
  - [Pick, AlarmClock]
  - [Put, AlarmClock, Desk]
  - [Pick, Cloth]
targets: {AlarmClock: alarmclock_1, Desk: desk_1, Cloth: cloth_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: cloth_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, cloth_1], [PickupObject, cloth_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, laundryhamper_1],
              [OpenObject, laundryhamper_1], [PutObject, laundryhamper_1], [CloseObject, laundryhamper_1]]
    seen_in_expert_run: false
goal:
  - {object: alarmclock_1, "on": desk_1}
  - {object: cloth_1, held: true}
expert:  # one block per sub-goal
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
  # [Pick, Cloth]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
expert_steps: 38
notes: "Place, then hold another (Pick AlarmClock; Put AlarmClock Desk; Pick Cloth); after sub-goal 1 the human shuts cloth_1 away in laundryhamper_1 (from drawer_1)."
