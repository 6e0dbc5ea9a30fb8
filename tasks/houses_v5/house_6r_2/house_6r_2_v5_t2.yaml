include: [_common.yaml]
id: house_6r_2_v5_t2
ego: {position: [6.0, 0.25], heading_deg: 180}
human: {position: [4.5, 7.5], heading_deg: 90}
instructions:
  clear: "Pick up the pepper shaker and place it on the plate. Then pick up the plate and set it on the shelf next to the house plant in the bedroom."
  medium: "Could you drop the pepper shaker on the plate and carry the plate over to the shelf next to the house plant in the bedroom?"
  vague: "When you tidy up, the pepper goes on the plate; then the plate can go on the shelf next to the house plant in the bedroom."
subgoals:
  - [Pick, PepperShaker]
  - [Put, PepperShaker, Plate]
  - [Pick, Plate]
  - [Put, Plate, Shelf]
targets: {Plate: plate_1, PepperShaker: peppershaker_1, Shelf: shelf_3}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: plate_1
    actions: [[GoToObject, plate_1], [PickupObject, plate_1], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: false
goal:
  - {object: peppershaker_1, "on": plate_1}
  - {object: plate_1, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, PepperShaker]
  - [[GoToObject, peppershaker_1], [PickupObject, peppershaker_1]]
  # [Put, PepperShaker, Plate]
  - [[GoToObject, plate_1], [PutObject, plate_1]]
  # [Pick, Plate]
  - [[GoToObject, plate_1], [PickupObject, plate_1]]
  # [Put, Plate, Shelf]
  - [[GoToObject, shelf_3], [PutObject, shelf_3]]
expert_steps: 121
notes: "Nest into a movable receptacle and carry it (Pick PepperShaker; Put PepperShaker Plate; Pick Plate; Put Plate Shelf); after sub-goal 2 the human carries plate_1 (with peppershaker_1 in it) from sink_1 to shelf_2."
