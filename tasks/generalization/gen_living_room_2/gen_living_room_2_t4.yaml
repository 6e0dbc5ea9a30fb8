include: [_common.yaml]
id: gen_living_room_2_t4
ego: {position: [4.0, 0.75], heading_deg: 270}
human: {position: [3.5, 3.0], heading_deg: 0}
instructions:
  clear: "Pick up the remote control and place it in the box. Then pick up the box and set it on the side table next to the sofa."
  medium: "Could you drop the remote control in the box and carry the box over to the side table next to the sofa?"
  vague: "I'm done with the thing for changing channels for now. Keep it in the box, and I'd like the box on the side table next to the couch."
subgoals:
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Box]
  - [Pick, Box]
  - [Put, Box, SideTable]
targets: {Box: box_1, RemoteControl: remotecontrol_1, SideTable: sidetable_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: false
goal:
  - {object: remotecontrol_1, in: box_1}
  - {object: box_1, "on": sidetable_1}
expert:  # one block per sub-goal
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
expert_steps: 47
notes: "Nest into a movable receptacle and carry it (Pick RemoteControl; Put RemoteControl Box; Pick Box; Put Box SideTable); after sub-goal 1 the human moves box_1 from sidetable_2 to sofa_1."
