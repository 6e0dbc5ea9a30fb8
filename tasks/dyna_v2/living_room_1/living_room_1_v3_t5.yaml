include: [_common.yaml]
id: living_room_1_v3_t5
ego: {position: [2.25, 1.25], heading_deg: 90}
human: {position: [4.0, 2.25], heading_deg: 270}
instructions:
  clear: "Pick up the watch and place it in the box. Then pick up the box and set it on the TV stand."
  medium: "Could you drop the watch in the box and carry the box over to the TV stand?"
  vague: "The thing I wear on my wrist should be kept in the box, and the box itself belongs on the TV stand."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Box]
  - [Pick, Box]
  - [Put, Box, TVStand]
targets: {Box: box_1, Watch: watch_1, TVStand: tvstand_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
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
expert_steps: 43
notes: "Nest into a movable receptacle and carry it (Pick Watch; Put Watch Box; Pick Box; Put Box TVStand); after sub-goal 1 the human moves box_1 from sidetable_1 to shelf_1."
