include: [_common.yaml]
id: house_6r_2_v5_t4
ego: {position: [6.0, 0.75], heading_deg: 270}
human: {position: [4.0, 7.25], heading_deg: 270}
instructions:
  clear: "Pick up the apple and put it on the desk next to the house plant in the bedroom, then pick up the pan and put it on the shelf next to the house plant in the bedroom."
  medium: "Could you put the apple on the desk next to the house plant in the bedroom and the pan on the shelf next to the house plant in the bedroom?"
  vague: "Things are all over the place in the kitchen. The fruit I bought should be on the desk next to the house plant in the bedroom, and I'd like the frying pan on the shelf next to the house plant in the bedroom too."
subgoals:
  - [Pick, Apple]
  - [Put, Apple, Desk]
  - [Pick, Pan]
  - [Put, Pan, Shelf]
targets: {Apple: apple_1, Desk: desk_1, Pan: pan_1, Shelf: shelf_3}
external_agent:
  - trigger: {at_step: 14}
    kind: near_original
    object: pan_1
    actions: [[GoToObject, pan_1], [PickupObject, pan_1], [GoToObject, cabinet_2], [OpenObject, cabinet_2],
              [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: false
goal:
  - {object: apple_1, "on": Desk}
  - {object: pan_1, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, Apple]
  - [[GoToObject, apple_1], [PickupObject, apple_1]]
  # [Put, Apple, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
  # [Pick, Pan]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, pan_1], [PickupObject, pan_1]]
  # [Put, Pan, Shelf]
  - [[GoToObject, shelf_3], [PutObject, shelf_3]]
expert_steps: 159
notes: "Two placements (Pick Apple; Put Apple Desk; Pick Pan; Put Pan Shelf); at ego step 14 the human shifts pan_1 a short way, from stove_1 to cabinet_2."
