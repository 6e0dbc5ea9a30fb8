include: [_common.yaml]
id: house_4_v3_t2
ego: {position: [3.0, 3.25], heading_deg: 270}
human: {position: [7.25, 1.25], heading_deg: 180}
instructions:
  clear: "Pick up the dish sponge and place it on the plate. Then pick up the plate and set it on the dresser in the living room."
  medium: "Please put the dish sponge on the plate, and then move the plate to the dresser in the living room."
  vague: "The thing I scrub dishes with should be kept on the plate, and the plate itself belongs on the dresser in the living room."
subgoals:
  - [Pick, DishSponge]
  - [Put, DishSponge, Plate]
  - [Pick, Plate]
  - [Put, Plate, Dresser]
targets: {Plate: plate_1, DishSponge: dishsponge_1, Dresser: dresser_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: plate_1
    actions: [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, plate_1], [PickupObject, plate_1],
              [GoToObject, cabinet_1], [CloseObject, cabinet_1], [GoToObject, countertop_1],
              [PutObject, countertop_1]]
    seen_in_expert_run: true
goal:
  - {object: dishsponge_1, "on": plate_1}
  - {object: plate_1, "on": Dresser}
expert:  # one block per sub-goal
  # [Pick, DishSponge]
  - [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, Plate]
  - [[GoToObject, plate_1], [PutObject, plate_1]]
  # [Pick, Plate]
  - [[GoToObject, plate_1], [PickupObject, plate_1]]
  # [Put, Plate, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 47
notes: "Nest into a movable receptacle and carry it (Pick DishSponge; Put DishSponge Plate; Pick Plate; Put Plate Dresser); after sub-goal 1 the human shifts plate_1 a short way, from cabinet_1 to countertop_1."
