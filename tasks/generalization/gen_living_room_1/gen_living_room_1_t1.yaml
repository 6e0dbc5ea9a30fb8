include: [_common.yaml]
id: gen_living_room_1_t1
ego: {position: [2.0, 3.25], heading_deg: 90}
human: {position: [4.25, 2.0], heading_deg: 180}
instructions:
  clear: "First pick up the vase and place it on the side table. Next, pick up the key chain and place it on the coffee table."
  medium: "I need the vase on the side table and the key chain on the coffee table, please."
  vague: "Before I sit down, I'd like the flower vase on the side table and my key ring on the coffee table."
subgoals:
  - [Pick, Vase]
  - [Put, Vase, SideTable]
  - [Pick, KeyChain]
  - [Put, KeyChain, CoffeeTable]
targets: {Vase: vase_1, SideTable: sidetable_1, KeyChain: keychain_1, CoffeeTable: coffeetable_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: keychain_1
    actions: [[GoToObject, keychain_1], [PickupObject, keychain_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: vase_1, "on": sidetable_1}
  - {object: keychain_1, "on": coffeetable_1}
expert:  # one block per sub-goal
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, KeyChain]
  - [[GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
expert_steps: 32
notes: "Two placements (Pick Vase; Put Vase SideTable; Pick KeyChain; Put KeyChain CoffeeTable); after sub-goal 1 the human moves keychain_1 from shelf_1 to tvstand_1."
