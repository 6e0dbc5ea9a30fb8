include: [_common.yaml]
id: bedroom_1_v3_t1
ego: {position: [2.5, 2.0], heading_deg: 90}
human: {position: [4.0, 2.75], heading_deg: 180}
instructions:
  clear: "Pick up the key chain and place it in the box. Then pick up the box and set it on the shelf."
  medium: "Please put my key chain in the box, and then move the box to the shelf."
  vague: "When you tidy up, my key ring goes in the box; then the box can go on the shelf."
subgoals:
  - [Pick, KeyChain]
  - [Put, KeyChain, Box]
  - [Pick, Box]
  - [Put, Box, Shelf]
targets: {Box: box_1, KeyChain: keychain_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: keychain_1
    actions: [[GoToObject, keychain_1], [PickupObject, keychain_1], [GoToObject, sidetable_1],
              [PutObject, sidetable_1]]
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
expert_steps: 44
notes: "Nest into a movable receptacle and carry it (Pick KeyChain; Put KeyChain Box; Pick Box; Put Box Shelf); before the ego starts the human moves keychain_1 from dresser_1 to sidetable_1."
