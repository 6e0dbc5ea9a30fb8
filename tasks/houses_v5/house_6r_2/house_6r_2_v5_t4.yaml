include: [_common.yaml]
id: house_6r_2_v5_t4
ego: {position: [6.25, 1.0], heading_deg: 180}
human: {position: [4.0, 7.25], heading_deg: 180}
instructions:
  clear: "Pick up the potato and put it on the plate, then pick up the lettuce and keep holding it."
  medium: "Please set the potato on the plate; after that, I'd like you to hold the lettuce."
  vague: "Once the potato for dinner is on the plate, could you hold on to a head of salad for me?"
subgoals:
  - [Pick, Potato]
  - [Put, Potato, Plate]
  - [Pick, Lettuce]
targets: {Potato: potato_1, Plate: plate_1, Lettuce: lettuce_1}
external_agent:
  - trigger: {at_step: 29}
    kind: near_original
    object: lettuce_1
    actions: [[GoToObject, lettuce_1], [PickupObject, lettuce_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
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
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, lettuce_1], [PickupObject, lettuce_1]]
expert_steps: 91
notes: "Place, then hold another (Pick Potato; Put Potato Plate; Pick Lettuce); at ego step 29 the human shifts lettuce_1 a short way, from countertop_1 to fridge_1."
