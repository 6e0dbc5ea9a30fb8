include: [_common.yaml]
id: house_6r_2_v5_t3
ego: {position: [5.5, 0.25], heading_deg: 180}
human: {position: [4.5, 8.0], heading_deg: 90}
instructions:
  clear: "Take the potato and place it on the plate. After that, pick up the lettuce and hold on to it."
  medium: "Could you put the potato on the plate and then grab the lettuce for me?"
  vague: "The potato for dinner should be on the plate. After that I'll need a head of salad, so please keep it in hand."
subgoals:
  - [Pick, Potato]
  - [Put, Potato, Plate]
  - [Pick, Lettuce]
targets: {Potato: potato_1, Plate: plate_1, Lettuce: lettuce_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: lettuce_1
    actions: [[GoToObject, lettuce_1], [PickupObject, lettuce_1], [GoToObject, dresser_3], [PutObject, dresser_3]]
    seen_in_expert_run: false
goal:
  - {object: potato_1, "on": plate_1}
  - {object: lettuce_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Potato]
  - [[GoToObject, microwave_1], [OpenObject, microwave_1], [GoToObject, potato_1], [PickupObject, potato_1]]
  # [Put, Potato, Plate]
  - [[GoToObject, plate_1], [PutObject, plate_1]]
  # [Pick, Lettuce]
  - [[GoToObject, lettuce_1], [PickupObject, lettuce_1]]
expert_steps: 159
notes: "Place, then hold another (Pick Potato; Put Potato Plate; Pick Lettuce); before the ego starts the human carries lettuce_1 from countertop_1 in the kitchen to dresser_3 in the bedroom."
