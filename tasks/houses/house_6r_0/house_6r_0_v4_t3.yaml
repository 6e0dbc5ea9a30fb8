include: [_common.yaml]
id: house_6r_0_v4_t3
ego: {position: [2.25, 1.25], heading_deg: 0}
human: {position: [3.0, 8.0], heading_deg: 90}
instructions:
  clear: "Open the cabinet next to the house plant in the living room, pick up the remote control, and put it in the cabinet; leave the cabinet open."
  medium: "Please put the remote in the cabinet next to the house plant in the living room and leave the cabinet open."
  vague: "I'd like the thing for changing channels in the cabinet next to the house plant in the living room, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Cabinet]
targets: {Cabinet: cabinet_1, RemoteControl: remotecontrol_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: remotecontrol_1
    actions: [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1], [GoToObject, shelf_3],
              [PutObject, shelf_3]]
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
expert_steps: 136
notes: "Open and put in (Open Cabinet; Pick RemoteControl; Put RemoteControl Cabinet); before the ego starts the human carries remotecontrol_1 from shelf_1 in the living room to shelf_3 in the bedroom."
