include: [_common.yaml]
id: gen_bedroom_2_t5
ego: {position: [4.25, 2.0], heading_deg: 0}
human: {position: [3.25, 2.5], heading_deg: 180}
instructions:
  clear: "Pick up the key chain and put it in the box, then pick up the box and put it on the armchair."
  medium: "Please put the key chain in the box, and then move the box to the armchair."
  vague: "I'm done with my key ring for now. Keep it in the box, and I'd like the box on the armchair."
subgoals:
  - [Pick, KeyChain]
  - [Put, KeyChain, Box]
  - [Pick, Box]
  - [Put, Box, ArmChair]
targets: {Box: box_1, KeyChain: keychain_1, ArmChair: armchair_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, desk_1], [PutObject, desk_1]]
    seen_in_expert_run: true
goal:
  - {object: keychain_1, in: box_1}
  - {object: box_1, "on": armchair_1}
expert:  # one block per sub-goal
  # [Pick, KeyChain]
  - [[GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, ArmChair]
  - [[GoToObject, armchair_1], [PutObject, armchair_1]]
expert_steps: 28
notes: "Nest into a movable receptacle and carry it (Pick KeyChain; Put KeyChain Box; Pick Box; Put Box ArmChair); after sub-goal 1 the human moves box_1 from shelf_1 to desk_1."
