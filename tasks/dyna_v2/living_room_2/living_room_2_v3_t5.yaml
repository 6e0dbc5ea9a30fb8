include: [_common.yaml]
id: living_room_2_v3_t5
ego: {position: [5.25, 2.75], heading_deg: 180}
human: {position: [1.0, 4.5], heading_deg: 180}
instructions:
  clear: "Pick up the key chain and put it on the armchair next to the painting, then pick up the box and put it on the coffee table."
  medium: "Please move my key chain to the armchair next to the painting, and after that the box to the coffee table."
  vague: "Before I sit down, I'd like my key ring on the armchair next to the painting and the little storage box on the coffee table."
subgoals:
  - [Pick, KeyChain]
  - [Put, KeyChain, ArmChair]
  - [Pick, Box]
  - [Put, Box, CoffeeTable]
targets: {KeyChain: keychain_1, ArmChair: armchair_1, Box: box_1, CoffeeTable: coffeetable_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: box_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, dresser_1], [PutObject, dresser_1]]
    seen_in_expert_run: true
goal:
  - {object: keychain_1, "on": ArmChair}
  - {object: box_1, "on": coffeetable_1}
expert:  # one block per sub-goal
  # [Pick, KeyChain]
  - [[GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, ArmChair]
  - [[GoToObject, armchair_1], [PutObject, armchair_1]]
  # [Pick, Box]
  - [[GoToObject, box_1], [PickupObject, box_1]]
  # [Put, Box, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
expert_steps: 61
notes: "Two placements (Pick KeyChain; Put KeyChain ArmChair; Pick Box; Put Box CoffeeTable); after sub-goal 1 the human moves box_1 from ottoman_1 to dresser_1."
