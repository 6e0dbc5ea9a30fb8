include: [_common.yaml]
id: house_3_v3_t3
ego: {position: [3.0, 2.75], heading_deg: 90}
human: {position: [6.25, 1.25], heading_deg: 180}
instructions:
  clear: "Pick up the watch in the living room and put it in the box in the living room, then pick up the box and put it on the side table next to the bed in the bedroom."
  medium: "Please put my watch in the living room in the box in the living room, and then move the box to the side table next to the bed in the bedroom."
  vague: "I'm done with the thing I wear on my wrist in the living room for now. Keep it in the box in the living room, and I'd like the box on the side table next to the bed in the bedroom."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Box]
  - [Pick, Box]
  - [Put, Box, SideTable]
targets: {Box: box_1, Watch: watch_1, SideTable: sidetable_3}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, chair_3], [PutObject, chair_3]]
    seen_in_expert_run: false
goal:
  - {object: watch_1, in: Box}
  - {object: box_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_3], [PutObject, sidetable_3]]
expert_steps: 135
notes: "Nest into a movable receptacle and carry it (Pick Watch; Put Watch Box; Pick Box; Put Box SideTable); before the ego starts the human carries watch_1 from sidetable_2 in the living room to chair_3 in the bedroom."
