include: [_common.yaml]
id: living_room_2_v3_t3
ego: {position: [5.0, 2.75], heading_deg: 90}
human: {position: [1.5, 4.25], heading_deg: 90}
instructions:
  clear: "Take the statue and place it on the coffee table. After that, pick up the key chain and hold on to it."
  medium: "Could you put the statue on the coffee table and then grab my key chain for me?"
  vague: "Once the little sculpture is on the coffee table, could you hold on to something to keep my keys together for me?"
subgoals:
  - [Pick, Statue]
  - [Put, Statue, CoffeeTable]
  - [Pick, KeyChain]
targets: {Statue: statue_1, CoffeeTable: coffeetable_1, KeyChain: keychain_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: keychain_1
    actions: [[GoToObject, keychain_1], [PickupObject, keychain_1], [GoToObject, box_1], [OpenObject, box_1],
              [PutObject, box_1], [CloseObject, box_1]]
    seen_in_expert_run: false
goal:
  - {object: statue_1, "on": coffeetable_1}
  - {object: keychain_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, CoffeeTable]
  - [[GoToObject, coffeetable_1], [PutObject, coffeetable_1]]
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1]]
expert_steps: 50
notes: "Place, then hold another (Pick Statue; Put Statue CoffeeTable; Pick KeyChain); before the ego starts the human shuts keychain_1 away in box_1 (from sidetable_2)."
