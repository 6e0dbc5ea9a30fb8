include: [_common.yaml]
id: house_3_v3_t4
ego: {position: [2.75, 3.0], heading_deg: 90}
human: {position: [7.0, 1.0], heading_deg: 270}
instructions:
  clear: "Pick up the plate and put it on the side table next to the bed in the bedroom, then pick up the pencil and put it on the shelf in the bedroom."
  medium: "Please move the plate to the side table next to the bed in the bedroom, and after that the pencil to the shelf in the bedroom."
  vague: "Before I sit down, I'd like the dinner plate on the side table next to the bed in the bedroom and the thing I sketch with on the shelf in the bedroom."
subgoals:
  - [Pick, Plate]
  - [Put, Plate, SideTable]
  - [Pick, Pencil]
  - [Put, Pencil, Shelf]
targets: {Plate: plate_1, SideTable: sidetable_3, Pencil: pencil_1, Shelf: shelf_2}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: plate_1
    actions: [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, plate_1], [PickupObject, plate_1],
              [GoToObject, cabinet_1], [CloseObject, cabinet_1], [GoToObject, countertop_2],
              [PutObject, countertop_2]]
    seen_in_expert_run: false
  - trigger: {at_step: 25}
    kind: moved_receptacle
    object: pencil_1
    actions: [[GoToObject, box_2], [PickupObject, box_2], [GoToObject, dresser_2], [PutObject, dresser_2]]
    seen_in_expert_run: false
goal:
  - {object: plate_1, "on": SideTable}
  - {object: pencil_1, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, Plate]
  - [[GoToObject, plate_1], [PickupObject, plate_1]]
  # [Put, Plate, SideTable]
  - [[GoToObject, sidetable_3], [PutObject, sidetable_3]]
  # [Pick, Pencil]
  - [[GoToObject, box_2], [OpenObject, box_2], [GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, Shelf]
  - [[GoToObject, shelf_2], [PutObject, shelf_2]]
expert_steps: 107
notes: "Two placements (Pick Plate; Put Plate SideTable; Pick Pencil; Put Pencil Shelf); before the ego starts the human moves plate_1 from cabinet_1 to countertop_2; at ego step 25 the human carries box_2 (with pencil_1) from desk_1 to dresser_2."
