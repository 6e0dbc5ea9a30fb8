include: [_common.yaml]
id: living_room_3_v3_t2
ego: {position: [1.75, 3.25], heading_deg: 90}
human: {position: [4.25, 1.5], heading_deg: 0}
instructions:
  clear: "Pick up the watch and place it in the box. Then pick up the box and set it on the shelf."
  medium: "Could you drop my watch in the box and carry the box over to the shelf?"
  vague: "I'm done with the thing I wear on my wrist for now. Keep it in the box, and I'd like the box on the shelf."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Box]
  - [Pick, Box]
  - [Put, Box, Shelf]
targets: {Box: box_1, Watch: watch_1, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sofa_1], [PutObject, sofa_1]]
    seen_in_expert_run: false
goal:
  - {object: watch_1, in: box_1}
  - {object: box_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 36
notes: "Nest into a movable receptacle and carry it (Pick Watch; Put Watch Box; Pick Box; Put Box Shelf); after sub-goal 1 the human shifts box_1 a short way, from coffeetable_1 to sofa_1."
