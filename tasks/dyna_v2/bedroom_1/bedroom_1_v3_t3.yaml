include: [_common.yaml]
id: bedroom_1_v3_t3
ego: {position: [1.5, 2.0], heading_deg: 180}
human: {position: [3.5, 2.75], heading_deg: 90}
instructions:
  clear: "Pick up the watch and put it on the chair, then pick up the cell phone and put it on the dresser."
  medium: "Could you put my watch on the chair and my phone on the dresser?"
  vague: "Let's tidy up: the thing I wear on my wrist goes on the chair, and my phone belongs on the dresser."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Chair]
  - [Pick, CellPhone]
  - [Put, CellPhone, Dresser]
targets: {Watch: watch_1, Chair: chair_1, CellPhone: cellphone_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: true
goal:
  - {object: watch_1, "on": chair_1}
  - {object: cellphone_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Chair]
  - [[GoToObject, chair_1], [PutObject, chair_1]]
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 39
notes: "Two placements (Pick Watch; Put Watch Chair; Pick CellPhone; Put CellPhone Dresser); before the ego starts the human moves watch_1 from dresser_1 to sidetable_1."
