include: [_common.yaml]
id: house_8r_1_v5_t4
ego: {position: [4.25, 2.75], heading_deg: 180}
human: {position: [2.25, 7.0], heading_deg: 0}
instructions:
  clear: "Take the salt shaker and place it on the side table next to the sofa in the living room. After that, pick up the spatula and hold on to it."
  medium: "Could you put the salt shaker on the side table next to the sofa in the living room and then grab the spatula for me?"
  vague: "Once the salt is on the side table next to the sofa in the living room, could you hold on to something to flip pancakes with for me?"
subgoals:
  - [Pick, SaltShaker]
  - [Put, SaltShaker, SideTable]
  - [Pick, Spatula]
targets: {SaltShaker: saltshaker_1, SideTable: sidetable_1, Spatula: spatula_1}
external_agent:
  - trigger: {at_step: 23}
    kind: moved_receptacle
    object: spatula_1
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, diningtable_1], [PutObject, diningtable_1]]
    seen_in_expert_run: false
goal:
  - {object: saltshaker_1, "on": SideTable}
  - {object: spatula_1, held: true}
expert:  # one block per sub-goal
  # [Pick, SaltShaker]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, Spatula]
  - [[GoToObject, spatula_1], [PickupObject, spatula_1]]
expert_steps: 85
notes: "Place, then hold another (Pick SaltShaker; Put SaltShaker SideTable; Pick Spatula); at ego step 23 the human carries mug_1 (with spatula_1) from countertop_1 to diningtable_1."
