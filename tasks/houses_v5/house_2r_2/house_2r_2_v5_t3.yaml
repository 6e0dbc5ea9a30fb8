include: [_common.yaml]
id: house_2r_2_v5_t3
ego: {position: [5.0, 2.0], heading_deg: 0}
human: {position: [7.5, 1.25], heading_deg: 90}
instructions:
  clear: "First pick up the mug and place it in the sink. Next, pick up the CD and place it on the dresser."
  medium: "Please move my mug to the sink, and after that the CD to the dresser."
  vague: "Before I sit down, I'd like my coffee mug in the sink and my music disc on the dresser."
subgoals:
  - [Pick, Mug]
  - [Put, Mug, Sink]
  - [Pick, CD]
  - [Put, CD, Dresser]
targets: {Mug: mug_1, Sink: sink_1, CD: cd_1, Dresser: dresser_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: cd_1
    actions: [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, cd_1], [PickupObject, cd_1],
              [GoToObject, cabinet_1], [CloseObject, cabinet_1], [GoToObject, diningtable_1],
              [PutObject, diningtable_1]]
    seen_in_expert_run: true
goal:
  - {object: mug_1, in: sink_1}
  - {object: cd_1, "on": dresser_1}
expert:  # one block per sub-goal
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
  # [Pick, CD]
  - [[GoToObject, cd_1], [PickupObject, cd_1]]
  # [Put, CD, Dresser]
  - [[GoToObject, dresser_1], [PutObject, dresser_1]]
expert_steps: 43
notes: "Two placements (Pick Mug; Put Mug Sink; Pick CD; Put CD Dresser); before the ego starts the human carries cd_1 from cabinet_1 in the living room to diningtable_1 in the kitchen."
