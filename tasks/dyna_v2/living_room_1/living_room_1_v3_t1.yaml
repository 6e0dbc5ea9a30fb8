include: [_common.yaml]
id: living_room_1_v3_t1
ego: {position: [1.25, 1.5], heading_deg: 180}
human: {position: [4.75, 2.75], heading_deg: 270}
instructions:
  clear: "Pick up the watch and place it in the box. Then pick up the box and set it on the side table next to the floor lamp."
  medium: "Please put the watch in the box, and then move the box to the side table next to the floor lamp."
  vague: "When you tidy up, the thing I wear on my wrist goes in the box; then the box can go on the side table next to the floor lamp."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Box]
  - [Pick, Box]
  - [Put, Box, SideTable]
targets: {Box: box_1, Watch: watch_1, SideTable: sidetable_2}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: watch_1, in: box_1}
  - {object: box_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
expert_steps: 47
notes: "Nest into a movable receptacle and carry it (Pick Watch; Put Watch Box; Pick Box; Put Box SideTable); before the ego starts the human moves box_1 from sidetable_1 to tvstand_1."
