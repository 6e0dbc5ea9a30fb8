include: [_common.yaml]
id: house_8r_1_v5_t2
ego: {position: [4.75, 2.25], heading_deg: 90}
human: {position: [2.25, 5.75], heading_deg: 90}
instructions:
  clear: "Take the knife and place it on the plate. After that, pick up the bread and hold on to it."
  medium: "Could you put the knife on the plate and then grab the bread for me?"
  vague: "Once the sharp knife is on the plate, could you hold on to something for sandwiches for me?"
subgoals:
  - [Pick, Knife]
  - [Put, Knife, Plate]
  - [Pick, Bread]
targets: {Knife: knife_1, Plate: plate_1, Bread: bread_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: bread_1
    actions: [[GoToObject, bread_1], [PickupObject, bread_1], [GoToObject, fridge_1], [OpenObject, fridge_1],
              [PutObject, fridge_1], [CloseObject, fridge_1]]
    seen_in_expert_run: false
goal:
  - {object: knife_1, "on": plate_1}
  - {object: bread_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Knife]
  - [[GoToObject, knife_1], [PickupObject, knife_1]]
  # [Put, Knife, Plate]
  - [[GoToObject, plate_1], [PutObject, plate_1]]
  # [Pick, Bread]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1], [GoToObject, bread_1], [PickupObject, bread_1]]
expert_steps: 58
notes: "Place, then hold another (Pick Knife; Put Knife Plate; Pick Bread); after sub-goal 2 the human shifts bread_1 a short way, from countertop_2 to fridge_1."
