include: [_common.yaml]
id: bedroom_3_t4
ego: {position: [3.5, 2.0], heading_deg: 0}
human: {position: [4.25, 3.5], heading_deg: 90}
instructions:
  clear: "Take the cloth and put it on the dresser."
  medium: "Please move the cloth over to the dresser."
  vague: "I left the cleaning rag somewhere in the bedroom; please help me find it and leave it on the dresser."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Dresser]
targets: {Cloth: cloth_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: cloth_1
    actions: [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1],
              [PickupObject, cloth_1], [GoToObject, laundryhamper_1], [CloseObject, laundryhamper_1],
              [GoToObject, drawer_1], [OpenObject, drawer_1], [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: true
goal:
  - {object: cloth_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 30
notes: "Pick and place (Pick Cloth; Put Cloth Dresser); before the ego starts the human shuts cloth_1 away in drawer_1 (from laundryhamper_1)."
