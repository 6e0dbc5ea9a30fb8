include: [_common.yaml]
id: gen_bedroom_2_t2
ego: {position: [4.25, 0.75], heading_deg: 90}
human: {position: [3.25, 2.0], heading_deg: 180}
instructions:
  clear: "First pick up the pencil and place it on the shelf. Next, pick up the watch and place it on the dresser."
  medium: "I need my pencil on the shelf and my watch on the dresser, please."
  vague: "Let's tidy up: the thing I sketch with goes on the shelf, and the thing I wear on my wrist belongs on the dresser."
subgoals:
  - [Pick, Pencil]
  - [Put, Pencil, Shelf]
  - [Pick, Watch]
  - [Put, Watch, Dresser]
targets: {Pencil: pencil_1, Shelf: shelf_1, Watch: watch_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: closed_receptacle
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: pencil_1, "on": shelf_1}
  - {object: watch_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Pencil]
  - [[GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Watch]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 41
notes: "Two placements (Pick Pencil; Put Pencil Shelf; Pick Watch; Put Watch Dresser); after sub-goal 2 the human shuts watch_1 away in box_1 (from chair_1)."
