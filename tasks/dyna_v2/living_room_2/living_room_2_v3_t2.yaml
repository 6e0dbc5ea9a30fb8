include: [_common.yaml]
id: living_room_2_v3_t2
ego: {position: [5.5, 3.25], heading_deg: 90}
human: {position: [2.0, 4.75], heading_deg: 90}
instructions:
  clear: "Open the box. Then pick up the remote control and put it inside the box. Finally, close the box."
  medium: "Please store the remote in the box; you'll have to open it first, and shut it when you're done."
  vague: "It's time to put the thing for changing channels away in the box; make sure it's shut afterwards."
subgoals:
  - [Open, Box]
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Box]
  - [Close, Box]
targets: {Box: box_1, RemoteControl: remotecontrol_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: remotecontrol_1
    actions: [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1], [GoToObject, sofa_1],
              [PutObject, sofa_1]]
    seen_in_expert_run: false
goal:
  - {object: remotecontrol_1, in: box_1}
  - {object: box_1, open: false}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
  # [Close, Box]
  - [[GoToObject, box_1], [CloseObject, box_1]]
expert_steps: 38
notes: "Open, put in, close (Open Box; Pick RemoteControl; Put RemoteControl Box; Close Box); after sub-goal 1 the human shifts remotecontrol_1 a short way, from coffeetable_1 to sofa_1."
