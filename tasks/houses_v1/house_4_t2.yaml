id: house_4_t2
benchmark_version: 1
scene: house_4
category: house
ego: {position: [3.25, 3.0], heading_deg: 180}
human: {position: [6.75, 0.75], heading_deg: 90}
instructions:
  clear: "Pick up the remote control and put it in the box in the living room, then pick up the box and put it on the TV stand."
  medium: "Could you drop the remote in the box in the living room and carry the box over to the TV stand?"
  vague: "I'm done with the thing for changing channels for now. Keep it in the box in the living room, and I'd like the box on the TV stand."
subgoals:
  - [Pick, RemoteControl]
  - [Put, RemoteControl, Box]
  - [Pick, Box]
  - [Put, Box, TVStand]
targets: {Box: box_1, RemoteControl: remotecontrol_1, TVStand: tvstand_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: remotecontrol_1
    actions: [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
  - trigger: {after_subgoal: 1}
    kind: other_room
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: true
goal:
  - {object: remotecontrol_1, in: box_1}
  - {object: box_1, "on": tvstand_1}
expert:  # one block per sub-goal
  # [Pick, RemoteControl]
  - [[GoToObject, remotecontrol_1], [PickupObject, remotecontrol_1]]
  # [Put, RemoteControl, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
expert_steps: 47
notes: "Nest into a movable receptacle and carry it (Pick RemoteControl; Put RemoteControl Box; Pick Box; Put Box TVStand); before the ego starts the human carries remotecontrol_1 from coffeetable_1 in the living room to countertop_1 in the kitchen; after sub-goal 1 the human carries box_1 from sidetable_1 in the living room to countertop_2 in the kitchen."
