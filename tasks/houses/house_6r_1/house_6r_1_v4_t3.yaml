include: [_common.yaml]
id: house_6r_1_v4_t3
ego: {position: [5.25, 0.25], heading_deg: 270}
human: {position: [1.0, 8.25], heading_deg: 270}
instructions:
  clear: "Pick up the butter knife and place it in the pan. Then pick up the pan and set it on the shelf next to the sofa in the living room."
  medium: "Could you drop the butter knife in the pan and carry the pan over to the shelf next to the sofa in the living room?"
  vague: "I'm done with the little knife for butter for now. Keep it in the pan, and I'd like the pan on the shelf next to the sofa in the living room."
subgoals:
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Pan]
  - [Pick, Pan]
  - [Put, Pan, Shelf]
targets: {Pan: pan_1, ButterKnife: butterknife_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: butterknife_1
    actions: [[GoToObject, butterknife_1], [PickupObject, butterknife_1], [GoToObject, shelf_3],
              [PutObject, shelf_3]]
    seen_in_expert_run: false
goal:
  - {object: butterknife_1, in: pan_1}
  - {object: pan_1, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Pan]
  - [[GoToObject, pan_1], [PutObject, pan_1]]
  # [Pick, Pan]
  - [[GoToObject, pan_1], [PickupObject, pan_1]]
  # [Put, Pan, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 180
notes: "Nest into a movable receptacle and carry it (Pick ButterKnife; Put ButterKnife Pan; Pick Pan; Put Pan Shelf); before the ego starts the human carries butterknife_1 from shelf_2 in the kitchen to shelf_3 in the bedroom."
