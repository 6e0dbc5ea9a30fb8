include: [_common.yaml]
id: living_room_2_t1
ego: {position: [5.75, 3.75], heading_deg: 0}
human: {position: [1.5, 4.5], heading_deg: 180}
instructions:
  clear: "Pick up the watch and put it on the dresser, then pick up the remote control and put it in the box."
  medium: "Please move my watch to the dresser, and after that the remote control to the box."
  vague: "Before I sit down, I'd like the thing I wear on my wrist on the dresser and the thing for changing channels in the box."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Dresser]
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Box]
targets: {Watch: watch_1, Dresser: dresser_1, RemoteControl: remotecontrol_1, Box: box_1}
external_agent:
  - trigger: {before_start: true}
    kind: moved_receptacle
    object: watch_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: false
goal:
  - {object: watch_1, "on": dresser_1}
  - {object: remotecontrol_1, in: box_1}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
expert_steps: 53
notes: "Two placements (Pick Watch; Put Watch Dresser; Pick RemoteControl; Put RemoteControl Box); before the ego starts the human carries box_1 (with watch_1) from ottoman_1 to sofa_1."
