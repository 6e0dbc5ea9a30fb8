include: [_common.yaml]
id: house_6r_2_v4_t4
ego: {position: [6.25, 0.5], heading_deg: 180}
human: {position: [5.0, 7.75], heading_deg: 90}
instructions:
  clear: "Take the cell phone from the coffee table in the living room and place it on the shelf next to the sofa in the living room. After that, pick up the spatula from the cup in the kitchen and hold on to it."
  medium: "Please set my cell phone from the coffee table in the living room on the shelf next to the sofa in the living room; after that, I'd like you to hold the spatula from the cup in the kitchen."
  vague: "Once my phone from the coffee table is on the shelf next to the sofa in the living room, could you hold on to something to flip pancakes with from the cup for me?"
subgoals:
  - [Pick, CellPhone]
  - [Put, CellPhone, Shelf]
  - [Pick, Spatula]
targets: {CellPhone: cellphone_1, Shelf: shelf_1, Spatula: spatula_2}
external_agent:
  - trigger: {at_step: 14}
    kind: moved_receptacle
    object: spatula_2
    actions: [[GoToObject, cup_1], [PickupObject, cup_1], [GoToObject, countertop_1], [PutObject, countertop_1]]
    seen_in_expert_run: false
goal:
  - {object: cellphone_1, "on": Shelf}
  - {object: spatula_2, held: true}
expert:  # one block per sub-goal
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Spatula]
  - [[GoToObject, spatula_2], [PickupObject, spatula_2]]
expert_steps: 86
notes: "Place, then hold another (Pick CellPhone; Put CellPhone Shelf; Pick Spatula); at ego step 14 the human carries cup_1 (with spatula_2) from coffeemachine_1 to countertop_1."
