include: [_common.yaml]
id: bedroom_1_v3_t5
ego: {position: [2.0, 1.5], heading_deg: 0}
human: {position: [3.5, 3.75], heading_deg: 180}
instructions:
  clear: "Open the box, then pick up the key chain and put it in the box. Leave the box open."
  medium: "Please put the key chain in the box and leave the box open."
  vague: "I'd like my key ring in the box, and leave it open so I can check on it."
subgoals:
  - [Open, Box]
  - [Pick, KeyChain]
  - [Put, KeyChain, Box]
targets: {Box: box_1, KeyChain: keychain_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: keychain_1
    actions: [[GoToObject, keychain_1], [PickupObject, keychain_1], [GoToObject, sidetable_1],
              [PutObject, sidetable_1]]
    seen_in_expert_run: false
goal:
  - {object: keychain_1, in: box_1}
  - {object: box_1, open: true}
expert:  # one block per sub-goal
  # [Open, Box]
  - [[GoToObject, box_1], [OpenObject, box_1]]
  # [Pick, KeyChain]
  - [[GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Box]
  - [[GoToObject, box_1], [PutObject, box_1]]
expert_steps: 45
notes: "Open and put in (Open Box; Pick KeyChain; Put KeyChain Box); after sub-goal 1 the human moves keychain_1 from dresser_1 to sidetable_1."
