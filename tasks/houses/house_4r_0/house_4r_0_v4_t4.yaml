include: [_common.yaml]
id: house_4r_0_v4_t4
ego: {position: [5.5, 4.25], heading_deg: 90}
human: {position: [2.75, 10.25], heading_deg: 90}
instructions:
  clear: "First pick up the pillow from the bed in the bedroom and place it on the sofa. Next, pick up the knife from the plate in the kitchen and place it on the shelf next to the TV stand in the living room."
  medium: "Could you put the pillow from the bed in the bedroom on the couch and the knife from the plate in the kitchen on the shelf next to the TV stand in the living room?"
  vague: "Before I sit down, I'd like the cushion from the bed on the sofa and the sharp knife from the plate on the shelf next to the TV stand in the living room."
subgoals:
  - [Pick, Pillow]
  - [Put, Pillow, Sofa]
  - [Pick, Knife]
  - [Put, Knife, Shelf]
targets: {Pillow: pillow_2, Sofa: sofa_1, Knife: knife_2, Shelf: shelf_1}
external_agent:
  - trigger: {at_step: 15}
    kind: moved_receptacle
    object: knife_2
    actions: [[GoToObject, plate_1], [PickupObject, plate_1], [GoToObject, countertop_3], [PutObject, countertop_3]]
    seen_in_expert_run: false
goal:
  - {object: pillow_2, "on": sofa_1}
  - {object: knife_2, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, Pillow]
  - [[GoToObject, pillow_2], [PickupObject, pillow_2]]
  # [Put, Pillow, Sofa]
  - [[GoToObject, sofa_1], [PutObject, sofa_1]]
  # [Pick, Knife]
  - [[GoToObject, knife_2], [PickupObject, knife_2]]
  # [Put, Knife, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 148
notes: "Two placements (Pick Pillow; Put Pillow Sofa; Pick Knife; Put Knife Shelf); at ego step 15 the human carries plate_1 (with knife_2) from countertop_1 to countertop_3."
