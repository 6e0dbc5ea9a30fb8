include: [_common.yaml]
id: house_8r_1_v4_t2
ego: {position: [5.25, 2.25], heading_deg: 90}
human: {position: [2.25, 6.75], heading_deg: 180}
instructions:
  clear: "Open the cabinet next to the TV stand in the living room, then pick up the remote control and put it in the cabinet. Leave the cabinet open."
  medium: "Please put the remote in the cabinet next to the TV stand in the living room and leave the cabinet open."
  vague: "I'd like the thing for changing channels in the cabinet next to the TV stand in the living room, and leave it open so I can check on it."
subgoals:
  - [Open, Cabinet]
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Cabinet]
targets: {Cabinet: cabinet_1, RemoteControl: remotecontrol_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: remotecontrol_1
    actions: [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1], [GoToObject, sofa_1],
              [PutObject, sofa_1]]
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
expert_steps: 36
notes: "Open and put in (Open Cabinet; Pick RemoteControl; Put RemoteControl Cabinet); after sub-goal 1 the human shifts remotecontrol_1 a short way, from sidetable_1 to sofa_1."
