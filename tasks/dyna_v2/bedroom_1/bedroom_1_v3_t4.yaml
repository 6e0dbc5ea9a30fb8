include: [_common.yaml]
id: bedroom_1_v3_t4
ego: {position: [1.5, 2.0], heading_deg: 270}
human: {position: [3.75, 3.5], heading_deg: 90}
instructions:
  clear: "Pick up the box and put it on the shelf, then pick up the watch and put it on the desk."
  medium: "Please move the box to the shelf, and after that my watch to the desk."
  vague: "Let's tidy up: the little storage box goes on the shelf, and the thing I wear on my wrist belongs on the desk."
subgoals:
  - [Pick, Box]
  - [Put, Box, Shelf]
  - [Pick, Watch]
  - [Put, Watch, Desk]
targets: {Box: box_1, Shelf: shelf_1, Watch: watch_1, Desk: desk_1}
external_agent:
  - trigger: {at_step: 21}
    kind: other_carrier
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: box_1, "on": shelf_1}
  - {object: watch_1, "on": desk_1}
expert:  # one block per sub-goal
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
expert_steps: 48
notes: "Two placements (Pick Box; Put Box Shelf; Pick Watch; Put Watch Desk); at ego step 21 the human moves watch_1 from dresser_1 to sidetable_1."
