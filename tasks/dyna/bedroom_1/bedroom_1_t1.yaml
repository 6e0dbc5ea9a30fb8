include: [_common.yaml]
id: bedroom_1_t1
ego: {position: [2.0, 1.5], heading_deg: 90}
human: {position: [4.0, 2.75], heading_deg: 90}
instructions:
  clear: "Pick up the key chain and place it in the box. Then pick up the box and set it on the shelf."
  medium: "Could you drop my key chain in the box and carry the box over to the shelf?"
  vague: "I'm done with my key ring for now. Keep it in the box, and I'd like the box on the shelf."
subgoals:
  - [Pick, KeyChain]
  - [Put, KeyChain, Box]
  - [Pick, Box]
  - [Put, Box, Shelf]
targets: {Box: box_1, KeyChain: keychain_1, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: moved_receptacle
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: keychain_1, in: box_1}
  - {object: box_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, KeyChain]
  - [[GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 33
notes: "Nest into a movable receptacle and carry it (Pick KeyChain; Put KeyChain Box; Pick Box; Put Box Shelf); after sub-goal 2 the human carries box_1 (with keychain_1 in it) from desk_1 to sidetable_2."
