include: [_common.yaml]
id: living_room_3_t1
ego: {position: [0.75, 3.5], heading_deg: 0}
human: {position: [4.25, 1.5], heading_deg: 90}
instructions:
  clear: "Pick up the candle and put it on the side table next to the house plant, then pick up the key chain and put it on the shelf."
  medium: "Could you put the candle on the side table next to the house plant and my key chain on the shelf?"
  vague: "Things are all over the place in the living room. The thing I light in the evening should be on the side table next to the house plant, and I'd like my key ring on the shelf too."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, SideTable]
  - [Pick, KeyChain]
  - [Put, KeyChain, Shelf]
targets: {Candle: candle_1, SideTable: sidetable_1, KeyChain: keychain_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, dresser_1], [PutObject, dresser_1]]
    seen_in_expert_run: true
  - trigger: {at_step: 20}
    kind: moved_receptacle
    object: keychain_1
    actions: [[GoToObject, box_1], [PickupObject, box_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: false
goal:
  - {object: candle_1, "on": sidetable_1}
  - {object: keychain_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 54
notes: "Two placements (Pick Candle; Put Candle SideTable; Pick KeyChain; Put KeyChain Shelf); before the ego starts the human moves candle_1 from sidetable_2 to dresser_1; at ego step 20 the human carries box_1 (with keychain_1) from coffeetable_1 to tvstand_1."
