include: [_common.yaml]
id: living_room_1_v3_t4
ego: {position: [0.75, 1.25], heading_deg: 0}
human: {position: [4.5, 2.5], heading_deg: 90}
instructions:
  clear: "Pick up the watch and place it in the box. Then pick up the box and set it on the TV stand."
  medium: "Please put the watch in the box, and then move the box to the TV stand."
  vague: "When you tidy up, the thing I wear on my wrist goes in the box; then the box can go on the TV stand."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Box]
  - [Pick, Box]
  - [Put, Box, TVStand]
targets: {Box: box_1, Watch: watch_1, TVStand: tvstand_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
    seen_in_expert_run: true
goal:
  - {object: watch_1, in: box_1}
  - {object: box_1, "on": tvstand_1}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
expert_steps: 48
notes: "Nest into a movable receptacle and carry it (Pick Watch; Put Watch Box; Pick Box; Put Box TVStand); after sub-goal 2 the human carries box_1 (with watch_1 in it) from sidetable_1 to coffeetable_1."
