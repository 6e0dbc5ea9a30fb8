include: [_common.yaml]
id: bedroom_3_v3_t3
ego: {position: [3.25, 2.25], heading_deg: 270}
human: {position: [4.25, 3.25], heading_deg: 0}
instructions:
  clear: "Pick up the watch and put it in the box, then pick up the box and put it on the shelf."
  medium: "Please put my watch in the box, and then move the box to the shelf."
  vague: "I'm done with the thing I wear on my wrist for now. Keep it in the box, and I'd like the box on the shelf."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Box]
  - [Pick, Box]
  - [Put, Box, Shelf]
targets: {Box: box_1, Watch: watch_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, drawer_1], [OpenObject, drawer_1],
              [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: true
goal:
  - {object: watch_1, in: box_1}
  - {object: box_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 57
notes: "Nest into a movable receptacle and carry it (Pick Watch; Put Watch Box; Pick Box; Put Box Shelf); before the ego starts the human shuts watch_1 away in drawer_1 (from dresser_1)."
