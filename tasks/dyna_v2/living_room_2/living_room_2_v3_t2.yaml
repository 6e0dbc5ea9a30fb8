include: [_common.yaml]
id: living_room_2_v3_t2
ego: {position: [5.75, 2.25], heading_deg: 0}
human: {position: [1.25, 4.5], heading_deg: 180}
instructions:
  clear: "Open the box, then pick up the remote control and put it in the box. Leave the box open."
  medium: "Please put the remote control in the box and leave the box open."
  vague: "The thing for changing channels needs to go in the box; just leave the box open afterwards."
subgoals:
  - [Open, Box]
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Box]
targets: {Box: box_1, RemoteControl: remotecontrol_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: remotecontrol_1
    actions: [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1], [GoToObject, armchair_2],
              [PutObject, armchair_2]]
    seen_in_expert_run: false
goal:
  - {object: remotecontrol_1, in: box_1}
  - {object: box_1, open: true}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
expert_steps: 59
notes: "Open and put in (Open Box; Pick RemoteControl; Put RemoteControl Box); after sub-goal 1 the human shifts remotecontrol_1 a short way, from coffeetable_1 to armchair_2."
