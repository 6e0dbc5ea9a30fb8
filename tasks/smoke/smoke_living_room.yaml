id: smoke_living_room
benchmark_version: 1
scene: living_room_1
category: living_room
ego: {position: [4.75, 3.25], heading_deg: 180}
human: {position: [4.5, 2.0], heading_deg: 0}
instructions:
  clear: "Go to the candle, pick it up, and place it on the side table next to the floor lamp."
  medium: "Please move the candle over to the side table next to the floor lamp."
  vague: "I left the thing I light in the evening somewhere in the living room; please help me find it and leave it on the side table next to the floor lamp."
subgoals:
  - [Pick, Candle]
  - [Put, Candle, SideTable]
targets: {Candle: candle_1, SideTable: sidetable_2}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: candle_1
    actions: [[GoToObject, candle_1], [PickupObject, candle_1], [GoToObject, coffeetable_1],
              [PutObject, coffeetable_1]]
    seen_in_expert_run: false
goal:
  - {object: candle_1, "on": sidetable_2}
expert:  # one block per sub-goal
  # [Pick, Candle]
  - [[GoToObject, candle_1], [PickupObject, candle_1]]
  # [Put, Candle, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
expert_steps: 12
notes: "Pick and place (Pick Candle; Put Candle SideTable); before the ego starts the human shifts candle_1 to another spot on coffeetable_1."
