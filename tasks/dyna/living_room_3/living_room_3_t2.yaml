include: [_common.yaml]
id: living_room_3_t2
ego: {position: [1.25, 4.0], heading_deg: 90}
human: {position: [3.5, 1.75], heading_deg: 180}
instructions:
  clear: "Pick up the watch and put it in the box, then pick up the box and put it on the side table next to the house plant."
  medium: "Could you drop the watch in the box and carry the box over to the side table next to the house plant?"
  vague: "I'm done with the thing I wear on my wrist for now. Keep it in the box, and I'd like the box on the side table next to the house plant."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Box]
  - [Pick, Box]
  - [Put, Box, SideTable]
targets: {Box: box_1, Watch: watch_1, SideTable: sidetable_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: watch_1, in: box_1}
  - {object: box_1, "on": sidetable_1}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
expert_steps: 38
notes: "Nest into a movable receptacle and carry it (Pick Watch; Put Watch Box; Pick Box; Put Box SideTable); after sub-goal 2 the human carries box_1 (with watch_1 in it) from coffeetable_1 to sidetable_2."
