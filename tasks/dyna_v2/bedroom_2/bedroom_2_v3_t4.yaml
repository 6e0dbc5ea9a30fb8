include: [_common.yaml]
id: bedroom_2_v3_t4
ego: {position: [2.5, 1.5], heading_deg: 0}
human: {position: [1.25, 3.0], heading_deg: 270}
instructions:
  clear: "Pick up the watch and put it in the box, then pick up the box and put it on the side table next to the bed."
  medium: "Could you drop my watch in the box and carry the box over to the side table next to the bed?"
  vague: "The thing I wear on my wrist should be kept in the box, and the box itself belongs on the side table next to the bed."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Box]
  - [Pick, Box]
  - [Put, Box, SideTable]
targets: {Box: box_1, Watch: watch_1, SideTable: sidetable_2}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, bed_1], [PutObject, bed_1]]
    seen_in_expert_run: true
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
expert_steps: 44
notes: "Nest into a movable receptacle and carry it (Pick Watch; Put Watch Box; Pick Box; Put Box SideTable); after sub-goal 2 the human carries box_1 (with watch_1 in it) from dresser_1 to bed_1."
