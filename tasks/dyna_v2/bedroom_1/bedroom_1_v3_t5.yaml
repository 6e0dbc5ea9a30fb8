include: [_common.yaml]
id: bedroom_1_v3_t5
ego: {position: [1.25, 1.25], heading_deg: 90}
human: {position: [3.5, 2.25], heading_deg: 90}
instructions:
  clear: "Take the alarm clock and place it on the dresser. After that, pick up the basketball and hold on to it."
  medium: "Please set my alarm clock on the dresser; after that, I'd like you to hold my basketball."
  vague: "The thing that wakes me up should be on the dresser. After that I'll need a ball to shoot hoops with, so please keep it in hand."
subgoals:
  - [Pick, AlarmClock]
  - [Put, AlarmClock, Dresser]
  - [Pick, BasketBall]
targets: {AlarmClock: alarmclock_1, Dresser: dresser_1, BasketBall: basketball_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: basketball_1
    actions: [[GoToObject, basketball_1], [PickupObject, basketball_1], [GoToObject, sidetable_2],
              [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: alarmclock_1, "on": dresser_1}
  - {object: basketball_1, held: true}
expert:  # one block per sub-goal
  # [Pick, AlarmClock]
  - [[GoToObject, alarmclock_1], [PickupObject, alarmclock_1]]
  # [Put, AlarmClock, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, BasketBall]
  - [[GoToObject, basketball_1], [PickupObject, basketball_1]]
expert_steps: 48
notes: "Place, then hold another (Pick AlarmClock; Put AlarmClock Dresser; Pick BasketBall); after sub-goal 2 the human moves basketball_1 from dresser_1 to sidetable_2."
