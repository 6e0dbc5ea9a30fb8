include: [_common.yaml]
id: house_6r_2_v5_t1
ego: {position: [5.75, 1.0], heading_deg: 180}
human: {position: [4.0, 7.5], heading_deg: 0}
instructions:
  clear: "Pick up the kettle and put it on the counter top next to the microwave in the kitchen, then pick up the plate and put it on the dresser next to the TV stand in the living room."
  medium: "Could you put the kettle on the counter next to the microwave in the kitchen and the plate on the dresser next to the TV stand in the living room?"
  vague: "Before I sit down, I'd like the thing I boil water in on the counter next to the microwave in the kitchen and the dinner plate on the dresser next to the TV stand in the living room."
subgoals:
  - [Pick, Kettle]
  - [Put, Kettle, CounterTop]
  - [Pick, Plate]
  - [Put, Plate, Dresser]
targets: {Kettle: kettle_1, CounterTop: countertop_1, Plate: plate_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, shelf_3], [PutObject, shelf_3]]
    seen_in_expert_run: false
goal:
  - {object: kettle_1, "on": CounterTop}
  - {object: plate_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, Plate]
  - [[GoToObject, plate_1], [PickupObject, plate_1]]
  # [Put, Plate, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 160
notes: "Two placements (Pick Kettle; Put Kettle CounterTop; Pick Plate; Put Plate Dresser); before the ego starts the human carries kettle_1 from countertop_2 in the kitchen to shelf_3 in the bedroom."
