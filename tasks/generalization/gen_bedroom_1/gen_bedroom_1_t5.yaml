include: [_common.yaml]
id: gen_bedroom_1_t5
ego: {position: [1.25, 1.0], heading_deg: 180}
human: {position: [3.75, 2.0], heading_deg: 0}
instructions:
  clear: "Pick up the key chain and place it in the box. Then pick up the box and set it on the bed."
  medium: "Please put my key chain in the box, and then move the box to the bed."
  vague: "I'm done with my key ring for now. Keep it in the box, and I'd like the box on the bed."
subgoals:
  - [Pick, KeyChain]
  - [Put, KeyChain, Box]
  - [Pick, Box]
  - [Put, Box, Bed]
targets: {Box: box_1, KeyChain: keychain_1, Bed: bed_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: keychain_1, in: box_1}
  - {object: box_1, "on": bed_1}
expert:  # one block per sub-goal
  # [Pick, KeyChain]
  - [[GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Bed]
  - [[GoToObject, bed_1], [PutObject, bed_1]]
expert_steps: 33
notes: "Nest into a movable receptacle and carry it (Pick KeyChain; Put KeyChain Box; Pick Box; Put Box Bed); after sub-goal 1 the human moves box_1 from desk_1 to sidetable_2."
