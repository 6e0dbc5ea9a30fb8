include: [_common.yaml]
id: bedroom_2_v3_t2
ego: {position: [2.5, 2.25], heading_deg: 90}
human: {position: [1.5, 3.0], heading_deg: 180}
instructions:
  clear: "First pick up the cloth and place it on the shelf. Next, pick up the laptop and place it on the dresser."
  medium: "Please move the cloth to the shelf, and after that the laptop to the dresser."
  vague: "Things are all over the place in the bedroom. The cleaning rag should be on the shelf, and I'd like my computer on the dresser too."
subgoals:
  - [Pick, Cloth]
  - [Put, Cloth, Shelf]
  - [Pick, Laptop]
  - [Put, Laptop, Dresser]
targets: {Cloth: cloth_1, Shelf: shelf_1, Laptop: laptop_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: laptop_1
    actions: [[GoToObject, laptop_1], [PickupObject, laptop_1], [GoToObject, chair_1], [PutObject, chair_1]]
    seen_in_expert_run: false
goal:
  - {object: cloth_1, "on": shelf_1}
  - {object: laptop_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Cloth]
  - [[GoToObject, laundryhamper_1], [OpenObject, laundryhamper_1], [GoToObject, cloth_1], [PickupObject, cloth_1]]
  # [Put, Cloth, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 37
notes: "Two placements (Pick Cloth; Put Cloth Shelf; Pick Laptop; Put Laptop Dresser); after sub-goal 1 the human shifts laptop_1 a short way, from desk_1 to chair_1."
