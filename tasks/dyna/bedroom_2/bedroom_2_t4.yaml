include: [_common.yaml]
id: bedroom_2_t4
ego: {position: [3.25, 2.5], heading_deg: 90}
human: {position: [0.75, 3.25], heading_deg: 180}
instructions:
  clear: "Take the cell phone and put it on the bed."
  medium: "Can you set my phone on the bed for me?"
  vague: "I'd like to make a few calls on the bed later, so could you leave something to make calls with there?"
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, Bed]
targets: {CellPhone: cellphone_1, Bed: bed_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: true
goal:
  - {object: cellphone_1, "on": bed_1}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
expert_steps: 29
notes: "Pick and place (Pick CellPhone; Put CellPhone Bed); before the ego starts the human shuts cellphone_1 away in box_1 (from dresser_1)."
