include: [_common.yaml]
id: bedroom_1_v3_t3
ego: {position: [2.75, 1.25], heading_deg: 90}
human: {position: [4.0, 3.25], heading_deg: 270}
instructions:
  clear: "Pick up the watch and put it on the chair, then pick up the CD and put it on the dresser."
  medium: "Please move the watch to the chair, and after that the CD to the dresser."
  vague: "Let's tidy up: the thing I wear on my wrist goes on the chair, and my music disc belongs on the dresser."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Chair]
  - [Pick, CD]
  - [Put, CD, Dresser]
targets: {Watch: watch_1, Chair: chair_1, CD: cd_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: watch_1, "on": chair_1}
  - {object: cd_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Chair]
  - [[GoToObject, chair_1], [PutObject, chair_1]]
  # [Pick, CD]
  - [[GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 39
notes: "Two placements (Pick Watch; Put Watch Chair; Pick CD; Put CD Dresser); before the ego starts the human moves watch_1 from dresser_1 to sidetable_1."
