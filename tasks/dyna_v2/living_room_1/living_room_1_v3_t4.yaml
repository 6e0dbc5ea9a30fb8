include: [_common.yaml]
id: living_room_1_v3_t4
ego: {position: [1.75, 0.75], heading_deg: 180}
human: {position: [4.5, 3.25], heading_deg: 270}
instructions:
  clear: "Pick up the newspaper and put it on the sofa, then pick up the key chain and keep holding it."
  medium: "Could you put the newspaper on the couch and then grab the key chain for me?"
  vague: "Today's paper should be on the sofa. After that I'll need something to keep my keys together, so please keep it in hand."
subgoals:
  - [Pick, Newspaper]
  - [Put, Newspaper, Sofa]
  - [Pick, KeyChain]
targets: {Newspaper: newspaper_1, Sofa: sofa_1, KeyChain: keychain_1}
external_agent:
  - trigger: {at_step: 18}
    kind: moved_receptacle
    object: keychain_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: true
goal:
  - {object: newspaper_1, "on": sofa_1}
  - {object: keychain_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Newspaper]
  - [[GoToObject, newspaper_1], [PickupObject, newspaper_1]]
  # [Put, Newspaper, Sofa]
  - [[GoToObject, sofa_1], [PutObject, sofa_1]]
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1],
     [GoToObject, keychain_1], [PickupObject, keychain_1]]
expert_steps: 51
notes: "Place, then hold another (Pick Newspaper; Put Newspaper Sofa; Pick KeyChain); at ego step 18 the human carries box_1 (with keychain_1) from sidetable_1 to tvstand_1."
