include: [_common.yaml]
id: living_room_2_v3_t5
ego: {position: [4.75, 3.25], heading_deg: 270}
human: {position: [1.5, 4.75], heading_deg: 90}
instructions:
  clear: "Pick up the candle and put it on the shelf next to the floor lamp, then pick up the cell phone and put it in the box."
  medium: "I need the candle on the shelf next to the floor lamp and my phone in the box, please."
  vague: "Let's tidy up: the thing I light in the evening goes on the shelf next to the floor lamp, and my phone belongs in the box."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, Shelf]
  - [Pick, CellPhone]
  - [Put, CellPhone, Box]
targets: {Candle: candle_1, Shelf: shelf_2, CellPhone: cellphone_1, Box: box_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_carrier
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, sidetable_1], [PutObject, sidetable_1]]
    seen_in_expert_run: false
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: cellphone_1
    actions: [[GoToObject, cellphone_1], [PickupObject, cellphone_1], [GoToObject, coffeetable_1],
              [PutObject, coffeetable_1]]
    seen_in_expert_run: false
goal:
  - {object: candle_1, "on": Shelf}
  - {object: cellphone_1, in: box_1}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, Shelf]
  - [[GoToObject, shelf_2], [PutObject, shelf_2]]
  # [Pick, CellPhone]
  - [[GoToObject, cellphone_1], [PickupObject, cellphone_1]]
  # [Put, CellPhone, Box]
  - [[GoToObject, box_1], [OpenObject, box_1], [PutObject, box_1]]
expert_steps: 62
notes: "Two placements (Pick Candle; Put Candle Shelf; Pick CellPhone; Put CellPhone Box); before the ego starts the human moves candle_1 from dresser_1 to sidetable_1; after sub-goal 2 the human moves cellphone_1 from tvstand_1 to coffeetable_1."
