include: [_common.yaml]
id: house_3r_1_v5_t4
ego: {position: [2.25, 4.25], heading_deg: 270}
human: {position: [3.0, 7.75], heading_deg: 0}
instructions:
  clear: "Open the drawer, then pick up the salt shaker and put it in the drawer. Leave the drawer open."
  medium: "Please put the salt shaker in the drawer and leave the drawer open."
  vague: "The salt needs to go in the drawer; just leave the drawer open afterwards."
subgoals:
  - [Open, Drawer]
  - [Pick, SaltShaker]
  - [Put, SaltShaker, Drawer]
targets: {Drawer: drawer_1, SaltShaker: saltshaker_1}
external_agent:
  - trigger: {at_step: 11}
    kind: closed_receptacle
    object: saltshaker_1
    actions: [[GoToObject, saltshaker_1], [PickupObject, saltshaker_1], [GoToObject, cabinet_2],
              [OpenObject, cabinet_2], [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: true
goal:
  - {object: saltshaker_1, in: drawer_1}
  - {object: drawer_1, open: true}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, SaltShaker]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, saltshaker_1], [PickupObject, saltshaker_1]]
  # [Put, SaltShaker, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
expert_steps: 70
notes: "Open and put in (Open Drawer; Pick SaltShaker; Put SaltShaker Drawer); at ego step 11 the human shuts saltshaker_1 away in cabinet_2 (from countertop_1)."
