include: [_common.yaml]
id: bedroom_1_v3_t2
ego: {position: [1.75, 1.75], heading_deg: 90}
human: {position: [3.75, 2.75], heading_deg: 90}
instructions:
  clear: "Pick up the cloth and put it on the dresser, then pick up the pencil and put it on the shelf."
  medium: "Could you put the cloth on the dresser and my pencil on the shelf?"
  vague: "Let's tidy up: the cleaning rag goes on the dresser, and the thing I sketch with belongs on the shelf."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Dresser]
  - [Pick, Pencil]
  - [Put, Pencil, Shelf]
targets: {Cloth: cloth_1, Dresser: dresser_1, Pencil: pencil_1, Shelf: shelf_1}
external_agent:
  - trigger: {at_step: 21}
    kind: near_original
    object: pencil_1
    actions: [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, pencil_1], [PickupObject, pencil_1],
              [GoToObject, box_1], [CloseObject, box_1], [GoToObject, chair_1], [PutObject, chair_1]]
    seen_in_expert_run: false
goal:
  - {object: cloth_1, "on": dresser_1}
  - {object: pencil_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, Pencil]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, pencil_1], [PickupObject, pencil_1]]
  # [Put, Pencil, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 39
notes: "Two placements (Pick Cloth; Put Cloth Dresser; Pick Pencil; Put Pencil Shelf); at ego step 21 the human shifts pencil_1 a short way, from box_1 to chair_1."
