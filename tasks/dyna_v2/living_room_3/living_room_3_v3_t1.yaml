include: [_common.yaml]
id: living_room_3_v3_t1
ego: {position: [1.0, 2.75], heading_deg: 180}
human: {position: [3.25, 1.25], heading_deg: 0}
instructions:
  clear: "Pick up the candle and put it on the dresser, then pick up the key chain and put it on the TV stand."
  medium: "Could you put the candle on the dresser and my key chain on the TV stand?"
  vague: "Before I sit down, I'd like the thing I light in the evening on the dresser and my key ring on the TV stand."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Dresser]
  - [Pick, KeyChain]
  - [Put, KeyChain, TVStand]
targets: {Candle: candle_1, Dresser: dresser_1, KeyChain: keychain_1, TVStand: tvstand_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: false
goal:
  - {object: candle_1, "on": dresser_1}
  - {object: keychain_1, "on": tvstand_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
  # [Pick, KeyChain]
  - [[GoToObject, box_1], [OpenObject, box_1], [GoToObject, keychain_1], [PickupObject, keychain_1]]
  # [Put, KeyChain, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
expert_steps: 42
notes: "Two placements (Pick Candle; Put Candle Dresser; Pick KeyChain; Put KeyChain TVStand); before the ego starts the human moves candle_1 from sidetable_2 to sidetable_1."
