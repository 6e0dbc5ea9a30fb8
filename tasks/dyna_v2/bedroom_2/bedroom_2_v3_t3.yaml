include: [_common.yaml]
id: bedroom_2_v3_t3
ego: {position: [2.75, 1.0], heading_deg: 90}
human: {position: [0.75, 3.25], heading_deg: 0}
instructions:
  clear: "Pick up the cell phone and put it on the side table next to the shelf, then pick up the CD and put it on the desk."
  medium: "Could you put the cell phone on the side table next to the shelf and the CD on the desk?"
  vague: "Things are all over the place in the bedroom. My phone should be on the side table next to the shelf, and I'd like my music disc on the desk too."
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, SideTable]
  - [Pick, CD]
  - [Put, CD, Desk]
targets: {CellPhone: cellphone_1, SideTable: sidetable_1, CD: cd_1, Desk: desk_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: true
goal:
  - {object: cellphone_1, "on": SideTable}
  - {object: cd_1, "on": desk_1}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, CD]
  - [[GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
expert_steps: 49
notes: "Two placements (Pick CellPhone; Put CellPhone SideTable; Pick CD; Put CD Desk); before the ego starts the human shuts cellphone_1 away in box_1 (from dresser_1)."
