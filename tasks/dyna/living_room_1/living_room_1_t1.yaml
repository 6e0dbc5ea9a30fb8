include: [_common.yaml]
id: living_room_1_t1
ego: {position: [1.5, 1.5], heading_deg: 0}
human: {position: [3.75, 2.5], heading_deg: 90}
instructions:
  clear: "Pick up the key chain and put it on the TV stand."
  medium: "The key chain belongs on the TV stand; could you take care of that?"
  vague: "Could you make sure there's something to keep my keys together on the TV stand?"
subgoals:
  - [Pick, KeyChain]
  - [Put, KeyChain, TVStand]
targets: {KeyChain: keychain_1, TVStand: tvstand_1}
external_agent:
  - trigger: {before_start: true}
    kind: moved_receptacle
    object: keychain_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: true
goal:
  - {object: keychain_1, "on": tvstand_1}
expert:  # one block per sub-goal
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
expert_steps: 50
notes: "Pick and place (Pick KeyChain; Put KeyChain TVStand); before the ego starts the human carries box_1 (with keychain_1) from sidetable_1 to sidetable_2."
