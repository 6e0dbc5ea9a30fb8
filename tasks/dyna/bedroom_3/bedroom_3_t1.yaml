include: [_common.yaml]
id: bedroom_3_t1
ego: {position: [1.75, 1.75], heading_deg: 90}
human: {position: [4.75, 3.5], heading_deg: 180}
instructions:
  clear: "First pick up the CD and place it on the chair. Next, pick up the key chain and place it on the shelf."
  medium: "Could you put the CD on the chair and my key chain on the shelf?"
  vague: "Things are all over the place in the bedroom. My music disc should be on the chair, and I'd like my key ring on the shelf too."
subgoals:
  - [Pick, CD]
  - [Put, CD, Chair]
  - [Pick, KeyChain]
  - [Put, KeyChain, Shelf]
targets: {CD: cd_1, Chair: chair_1, KeyChain: keychain_1, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: moved_receptacle
    object: keychain_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, bed_1], [PutObject, bed_1]]
    seen_in_expert_run: false
goal:
  - {object: cd_1, "on": chair_1}
  - {object: keychain_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, CD]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Chair]
  - [[GoToObject, chair_1], [PutObject, chair_1]]
  # [Pick, KeyChain]
  - [[GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 51
notes: "Two placements (Pick CD; Put CD Chair; Pick KeyChain; Put KeyChain Shelf); after sub-goal 1 the human carries box_1 (with keychain_1) from dresser_1 to bed_1."
