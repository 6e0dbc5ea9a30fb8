include: [_common.yaml]
id: house_8r_0_v4_t4
ego: {position: [1.25, 2.0], heading_deg: 180}
human: {position: [4.25, 6.5], heading_deg: 180}
instructions:
  clear: "Take the statue and place it on the dresser next to the TV stand in the living room. After that, pick up the knife from the pan in the kitchen and hold on to it."
  medium: "Could you put the statue on the dresser next to the TV stand in the living room and then grab the knife from the pan in the kitchen for me?"
  vague: "Once the little sculpture is on the dresser next to the TV stand in the living room, could you hold on to something sharp to cut with from the pan for me?"
subgoals:
  - [Pick, Statue]
  - [Put, Statue, Dresser]
  - [Pick, Knife]
targets: {Statue: statue_1, Dresser: dresser_1, Knife: knife_2}
external_agent:
  - trigger: {at_step: 16}
    kind: moved_receptacle
    object: knife_2
    actions: [[GoToObject, pan_1], [PickupObject, pan_1], [GoToObject, countertop_3], [PutObject, countertop_3]]
    seen_in_expert_run: true
goal:
  - {object: statue_1, "on": Dresser}
  - {object: knife_2, held: true}
expert:  # one block per sub-goal
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, Knife]
  - [[GoToObject, knife_2], [PickupObject, knife_2], [GoToObject, knife_2], [PickupObject, knife_2]]
expert_steps: 61
notes: "Place, then hold another (Pick Statue; Put Statue Dresser; Pick Knife); at ego step 16 the human carries pan_1 (with knife_2) from countertop_2 to countertop_3."
