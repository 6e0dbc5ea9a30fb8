include: [_common.yaml]
id: bedroom_3_v3_t3
ego: {position: [3.0, 1.75], heading_deg: 180}
human: {position: [5.0, 3.5], heading_deg: 180}
instructions:
  clear: "First pick up the pen and place it on the dresser. Next, pick up the cell phone and place it on the bed."
  medium: "Please move the pen to the dresser, and after that the cell phone to the bed."
  vague: "Things are all over the place in the bedroom. The thing I write with should be on the dresser, and I'd like my phone on the bed too."
subgoals:
  - [Pick, Pen]
  - [Put, Pen, Dresser]
  - [Pick, CellPhone]
  - [Put, CellPhone, Bed]
targets: {Pen: pen_1, Dresser: dresser_1, CellPhone: cellphone_1, Bed: bed_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: pen_1
    actions: [[GoToObject, pen_1], [PickupObject, pen_1], [GoToObject, drawer_1], [OpenObject, drawer_1],
              [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: true
goal:
  - {object: pen_1, "on": dresser_1}
  - {object: cellphone_1, "on": bed_1}
expert:  # one block per sub-goal
  # [Pick, Pen]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, pen_1], [PickupObject, pen_1]]
  # [Put, Pen, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
expert_steps: 55
notes: "Two placements (Pick Pen; Put Pen Dresser; Pick CellPhone; Put CellPhone Bed); before the ego starts the human shuts pen_1 away in drawer_1 (from desk_1)."
