include: [_common.yaml]
id: living_room_3_v3_t3
ego: {position: [0.25, 3.75], heading_deg: 0}
human: {position: [4.0, 1.25], heading_deg: 270}
instructions:
  clear: "Pick up the remote control from the sofa and put it on the dresser, then pick up the candle and put it on the TV stand."
  medium: "I need the remote from the sofa on the dresser and the candle on the TV stand, please."
  vague: "Before I sit down, I'd like the thing for changing channels from the sofa on the dresser and the thing I light in the evening on the TV stand."
subgoals:
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Dresser]
  - [Pick, Candle]
  - [Put, Candle, TVStand]
targets: {RemoteControl: remotecontrol_1, Dresser: dresser_1, Candle: candle_1, TVStand: tvstand_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: remotecontrol_1
    actions: [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1], [GoToObject, box_1],
              [OpenObject, box_1], [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: true
goal:
  - {object: remotecontrol_1, "on": dresser_1}
  - {object: candle_1, "on": tvstand_1}
expert:  # one block per sub-goal
  # [Pick, RemoteControl]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
expert_steps: 36
notes: "Two placements (Pick RemoteControl; Put RemoteControl Dresser; Pick Candle; Put Candle TVStand); before the ego starts the human shuts remotecontrol_1 away in box_1 (from sofa_1)."
