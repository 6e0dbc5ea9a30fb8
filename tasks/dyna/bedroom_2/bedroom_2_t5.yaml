include: [_common.yaml]
id: bedroom_2_t5
ego: {position: [3.0, 2.75], heading_deg: 0}
human: {position: [1.0, 3.25], heading_deg: 90}
instructions:
  clear: "Pick up the pencil and put it in the box, then pick up the box and put it on the side table next to the bed."
  medium: "Could you drop my pencil in the box and carry the box over to the side table next to the bed?"
  vague: "I'm done with the thing I sketch with for now. Keep it in the box, and I'd like the box on the side table next to the bed."
subgoals:
  - [Pick, Pencil]
  - [Put, Pencil, Box]
  - [Pick, Box]
  - [Put, Box, SideTable]
targets: {Box: box_1, Pencil: pencil_1, SideTable: sidetable_2}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, dresser_1], [PutObject, dresser_1]]
    seen_in_expert_run: false
goal:
  - {object: pencil_1, in: box_1}
  - {object: box_1, "on": sidetable_2}
expert:  # one block per sub-goal
  # [Pick, Pencil]
  - [[GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
expert_steps: 23
notes: "Nest into a movable receptacle and carry it (Pick Pencil; Put Pencil Box; Pick Box; Put Box SideTable); after sub-goal 1 the human shifts box_1 to another spot on dresser_1."
