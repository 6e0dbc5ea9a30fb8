include: [_common.yaml]
id: kitchen_1_t5
ego: {position: [0.75, 2.0], heading_deg: 270}
human: {position: [3.5, 0.75], heading_deg: 270}
instructions:
  clear: "Pick up the butter knife and place it in the cup. Then pick up the cup and set it on the shelf."
  medium: "Please put the butter knife in the cup, and then move the cup to the shelf."
  vague: "I'm done with the little knife for butter for now. Keep it in the cup, and I'd like the cup on the shelf."
subgoals:
  - [Pick, ButterKnife]
  - [Put, ButterKnife, Cup]
  - [Pick, Cup]
  - [Put, Cup, Shelf]
targets: {Cup: cup_1, ButterKnife: butterknife_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: butterknife_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, butterknife_1],
              [PickupObject, butterknife_1], [GoToObject, drawer_1], [CloseObject, drawer_1],
              [GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: false
goal:
  - {object: butterknife_1, in: cup_1}
  - {object: cup_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, ButterKnife]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, Cup]
  - [[GoToObject, cup_1], [PutObject, cup_1]]
  # [Pick, Cup]
  - [[GoToObject, cup_1], [PickupObject, cup_1]]
  # [Put, Cup, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 38
notes: "Nest into a movable receptacle and carry it (Pick ButterKnife; Put ButterKnife Cup; Pick Cup; Put Cup Shelf); before the ego starts the human shuts butterknife_1 away in cabinet_1 (from drawer_1)."
