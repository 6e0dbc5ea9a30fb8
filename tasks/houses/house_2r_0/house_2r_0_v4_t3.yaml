include: [_common.yaml]
id: house_2r_0_v4_t3
ego: {position: [0.5, 2.25], heading_deg: 90}
human: {position: [11.0, 2.5], heading_deg: 270}
instructions:
  clear: "Pick up the candle and put it on the dining table, then pick up the mug and keep holding it."
  medium: "Could you put the candle on the dining table and then grab my mug for me?"
  vague: "Once the thing I light in the evening is on the dining table, could you hold on to something for my coffee for me?"
subgoals:
  - [Pick, Candle]
  - [Put, Candle, DiningTable]
  - [Pick, Mug]
targets: {Candle: candle_1, DiningTable: diningtable_1, Mug: mug_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: mug_1
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, mug_1], [PickupObject, mug_1],
              [GoToObject, cabinet_2], [CloseObject, cabinet_2], [GoToObject, sidetable_2], [PutObject, sidetable_2]]
    seen_in_expert_run: false
goal:
  - {object: candle_1, "on": diningtable_1}
  - {object: mug_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
expert_steps: 59
notes: "Place, then hold another (Pick Candle; Put Candle DiningTable; Pick Mug); before the ego starts the human carries mug_1 from cabinet_2 in the kitchen to sidetable_2 in the living room."
