include: [_common.yaml]
id: house_8r_2_v5_t2
ego: {position: [3.5, 0.5], heading_deg: 270}
human: {position: [3.25, 8.25], heading_deg: 180}
instructions:
  clear: "Open the drawer next to the microwave in the kitchen, pick up the dish sponge, put it in the drawer, and close the drawer."
  medium: "Can you put the dish sponge away in the drawer next to the microwave in the kitchen and close it afterwards?"
  vague: "It's time to put the thing I scrub dishes with away in the drawer next to the microwave in the kitchen; make sure it's shut afterwards."
subgoals:
  - [Open, Drawer]
  - [Pick, DishSponge]
  - [Put, DishSponge, Drawer]
  - [Close, Drawer]
targets: {Drawer: drawer_1, DishSponge: dishsponge_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: closed_receptacle
    object: dishsponge_1
    actions: [[GoToObject, dishsponge_1], [PickupObject, dishsponge_1], [GoToObject, cabinet_2],
              [OpenObject, cabinet_2], [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: false
goal:
  - {object: dishsponge_1, in: Drawer}
  - {object: drawer_1, open: false}
expert:  # one block per sub-goal
  # [Open, Drawer]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1]]
  # [Pick, DishSponge]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, dishsponge_1], [PickupObject, dishsponge_1]]
  # [Put, DishSponge, Drawer]
  - [[GoToObject, drawer_1], [PutObject, drawer_1]]
  # [Close, Drawer]
  - [[GoToObject, drawer_1], [CloseObject, drawer_1]]
expert_steps: 61
notes: "Open, put in, close (Open Drawer; Pick DishSponge; Put DishSponge Drawer; Close Drawer); after sub-goal 1 the human shuts dishsponge_1 away in cabinet_2 (from countertop_2)."
