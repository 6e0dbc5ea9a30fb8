include: [_common.yaml]
id: house_3r_2_v5_t4
ego: {position: [1.25, 3.75], heading_deg: 90}
human: {position: [2.0, 8.0], heading_deg: 0}
instructions:
  clear: "Open the refrigerator, pick up the bread from the pot in the kitchen, and put it in the refrigerator; leave the refrigerator open."
  medium: "Could you open the refrigerator and put the bread from the pot in the kitchen inside? You can leave it open."
  vague: "The loaf from the pot needs to go in the fridge; just leave the fridge open afterwards."
subgoals:
  - [Open, Fridge]
  - [Pick, Bread]
  - [Put, Bread, Fridge]
targets: {Fridge: fridge_1, Bread: bread_2}
external_agent:
  - trigger: {at_step: 19}
    kind: moved_receptacle
    object: bread_2
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, pot_1], [PickupObject, pot_1],
              [GoToObject, cabinet_2], [CloseObject, cabinet_2], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: bread_2, in: fridge_1}
  - {object: fridge_1, open: true}
expert:  # one block per sub-goal
  # [Open, Fridge]
  - [[GoToObject, fridge_1], [OpenObject, fridge_1]]
  # [Pick, Bread]
  - [[GoToObject, bread_2], [PickupObject, bread_2]]
  # [Put, Bread, Fridge]
  - [[GoToObject, fridge_1], [PutObject, fridge_1]]
expert_steps: 53
notes: "Open and put in (Open Fridge; Pick Bread; Put Bread Fridge); at ego step 19 the human carries pot_1 (with bread_2) from cabinet_2 to sink_1."
