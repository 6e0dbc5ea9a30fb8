include: [_common.yaml]
id: house_8r_0_v4_t3
ego: {position: [1.75, 2.5], heading_deg: 0}
human: {position: [4.5, 6.75], heading_deg: 0}
instructions:
  clear: "Open the cabinet next to the TV stand in the living room, pick up the remote control, and put it in the cabinet; leave the cabinet open."
  medium: "Could you open the cabinet next to the TV stand in the living room and put the remote control inside? You can leave it open."
  vague: "I'd like the thing for changing channels in the cabinet next to the TV stand in the living room, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Cabinet]
targets: {Cabinet: cabinet_1, RemoteControl: remotecontrol_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: remotecontrol_1
    actions: [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1], [GoToObject, dresser_2],
              [PutObject, dresser_2]]
    seen_in_expert_run: false
goal:
  - {object: remotecontrol_1, in: Cabinet}
  - {object: cabinet_1, open: true}
expert:  # one block per sub-goal
  # [Open, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1]]
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Cabinet]
  - [[GoToObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 102
notes: "Open and put in (Open Cabinet; Pick RemoteControl; Put RemoteControl Cabinet); before the ego starts the human carries remotecontrol_1 from dresser_1 in the living room to dresser_2 in the bedroom."
