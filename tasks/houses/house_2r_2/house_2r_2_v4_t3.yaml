include: [_common.yaml]
id: house_2r_2_v4_t3
ego: {position: [5.0, 2.25], heading_deg: 90}
human: {position: [7.5, 1.25], heading_deg: 180}
instructions:
  clear: "First pick up the pan and place it on the dining table. Next, pick up the statue and place it on the dresser."
  medium: "Please move the pan to the dining table, and after that the statue to the dresser."
  vague: "Before I sit down, I'd like the frying pan on the dining table and the little sculpture on the dresser."
subgoals:
  - [Pick, Pan]
  - [Put, Pan, DiningTable]
  - [Pick, Statue]
  - [Put, Statue, Dresser]
targets: {Pan: pan_1, DiningTable: diningtable_1, Statue: statue_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: pan_1
    actions: [[GoToObject, pan_1], [PickupObject, pan_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: pan_1, "on": diningtable_1}
  - {object: statue_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Pan]
  - [[GoToObject, pan_1], [PickupObject, pan_1]]
  # [Put, Pan, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 38
notes: "Two placements (Pick Pan; Put Pan DiningTable; Pick Statue; Put Statue Dresser); before the ego starts the human carries pan_1 from countertop_2 in the kitchen to shelf_1 in the living room."
