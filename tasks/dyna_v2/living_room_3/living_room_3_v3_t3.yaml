include: [_common.yaml]
id: living_room_3_v3_t3
ego: {position: [1.0, 3.75], heading_deg: 90}
human: {position: [3.5, 1.25], heading_deg: 0}
instructions:
  clear: "Pick up the watch and put it on the ottoman, then pick up the candle and keep holding it."
  medium: "Please set the watch on the ottoman; after that, I'd like you to hold the candle."
  vague: "The thing I wear on my wrist should be on the ottoman. After that I'll need something to light, so please keep it in hand."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Ottoman]
  - [Pick, Candle]
targets: {Watch: watch_1, Ottoman: ottoman_1, Candle: candle_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: watch_1, "on": ottoman_1}
  - {object: candle_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Ottoman]
  - [[GoToObject, ottoman_1], [PutObject, ottoman_1]]
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
expert_steps: 47
notes: "Place, then hold another (Pick Watch; Put Watch Ottoman; Pick Candle); before the ego starts the human shuts watch_1 away in box_1 (from dresser_1)."
