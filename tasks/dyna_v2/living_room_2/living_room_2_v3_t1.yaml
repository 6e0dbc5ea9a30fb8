include: [_common.yaml]
id: living_room_2_v3_t1
ego: {position: [5.0, 2.75], heading_deg: 0}
human: {position: [2.0, 4.5], heading_deg: 270}
instructions:
  clear: "First pick up the watch and place it on the armchair next to the painting. Next, pick up the vase and place it on the shelf next to the dresser."
  medium: "Could you put my watch on the armchair next to the painting and the vase on the shelf next to the dresser?"
  vague: "Let's tidy up: the thing I wear on my wrist goes on the armchair next to the painting, and the flower vase belongs on the shelf next to the dresser."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, ArmChair]
  - [Pick, Vase]
  - [Put, Vase, Shelf]
targets: {Watch: watch_1, ArmChair: armchair_1, Vase: vase_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: watch_1
    actions: [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, watch_1], [PickupObject, watch_1],
              [GoToObject, box_1], [CloseObject, box_1], [GoToObject, armchair_2], [PutObject, armchair_2]]
    seen_in_expert_run: false
goal:
  - {object: watch_1, "on": ArmChair}
  - {object: vase_1, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, ArmChair]
  - [[GoToObject, armchair_1], [PutObject, armchair_1]]
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 45
notes: "Two placements (Pick Watch; Put Watch ArmChair; Pick Vase; Put Vase Shelf); before the ego starts the human moves watch_1 from box_1 to armchair_2."
