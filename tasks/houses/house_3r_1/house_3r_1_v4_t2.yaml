include: [_common.yaml]
id: house_3r_1_v4_t2
ego: {position: [2.5, 3.5], heading_deg: 0}
human: {position: [3.0, 7.25], heading_deg: 180}
instructions:
  clear: "First pick up the baseball bat and place it on the armchair. Next, pick up the cloth and place it on the dresser next to the laundry hamper in the bedroom."
  medium: "Please move the baseball bat to the armchair, and after that the cloth to the dresser next to the laundry hamper in the bedroom."
  vague: "Let's tidy up: the bat from the game goes on the armchair, and the cleaning rag belongs on the dresser next to the laundry basket in the bedroom."
subgoals:
  - [Pick, BaseballBat]
  - [Put, BaseballBat, ArmChair]
  - [Pick, Cloth]
  - [Put, Cloth, Dresser]
targets: {BaseballBat: baseballbat_1, ArmChair: armchair_1, Cloth: cloth_1, Dresser: dresser_2}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: cloth_1
    actions: [[GoToObject, cloth_1], [PickupObject, cloth_1], [GoToObject, laundryhamper_1],
              [OpenObject, laundryhamper_1], [PutObject, laundryhamper_1], [CloseObject, laundryhamper_1]]
    seen_in_expert_run: false
goal:
  - {object: baseballbat_1, "on": armchair_1}
  - {object: cloth_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, BaseballBat]
  - [[GoToObject, baseballbat_1], [PickupObject, baseballbat_1]]
  # [Put, BaseballBat, ArmChair]
  - [[GoToObject, armchair_1], [PutObject, armchair_1]]
  # [Pick, Cloth]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Dresser]
  - [[GoToObject, dresser_2], [PutObject, dresser_2]]
expert_steps: 112
notes: "Two placements (Pick BaseballBat; Put BaseballBat ArmChair; Pick Cloth; Put Cloth Dresser); after sub-goal 2 the human shifts cloth_1 a short way, from shelf_3 to laundryhamper_1."
