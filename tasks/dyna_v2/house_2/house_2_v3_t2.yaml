include: [_common.yaml]
id: house_2_v3_t2
ego: {position: [2.5, 2.75], heading_deg: 0}
human: {position: [7.25, 1.0], heading_deg: 180}
instructions:
  clear: "Pick up the remote control and place it in the box. Then pick up the box and set it on the side table next to the sofa in the living room."
  medium: "Could you drop the remote control in the box and carry the box over to the side table next to the couch in the living room?"
  vague: "The thing for changing channels should be kept in the box, and the box itself belongs on the side table next to the sofa in the living room."
subgoals:
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Box]
  - [Pick, Box]
  - [Put, Box, SideTable]
targets: {Box: box_1, RemoteControl: remotecontrol_1, SideTable: sidetable_2}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: true
goal:
  - {object: remotecontrol_1, in: box_1}
  - {object: box_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
expert_steps: 37
notes: "Nest into a movable receptacle and carry it (Pick RemoteControl; Put RemoteControl Box; Pick Box; Put Box SideTable); after sub-goal 1 the human shifts box_1 a short way, from sidetable_1 to sofa_1."
