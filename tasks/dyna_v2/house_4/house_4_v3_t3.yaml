include: [_common.yaml]
id: house_4_v3_t3
ego: {position: [2.5, 2.75], heading_deg: 0}
human: {position: [7.0, 1.25], heading_deg: 0}
instructions:
  clear: "First pick up the watch in the living room and place it on the chair in the bedroom. Next, pick up the knife and place it in the sink in the kitchen."
  medium: "Could you put my watch in the living room on the chair in the bedroom and the knife in the sink in the kitchen?"
  vague: "Let's tidy up: the thing I wear on my wrist in the living room goes on the chair in the bedroom, and the sharp knife belongs in the sink in the kitchen."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, Chair]
  - [Pick, Knife]
  - [Put, Knife, Sink]
targets: {Watch: watch_1, Chair: chair_3, Knife: knife_1, Sink: sink_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, shelf_2], [PutObject, shelf_2]]
    seen_in_expert_run: true
goal:
  - {object: watch_1, "on": Chair}
  - {object: knife_1, in: Sink}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Chair]
  - [[GoToObject, chair_3], [PutObject, chair_3]]
  # [Pick, Knife]
  - [[GoToObject, knife_1], [PickupObject, knife_1]]
  # [Put, Knife, Sink]
  - [[GoToObject, sink_1], [PutObject, sink_1]]
expert_steps: 144
notes: "Two placements (Pick Watch; Put Watch Chair; Pick Knife; Put Knife Sink); before the ego starts the human carries watch_1 from sidetable_2 in the living room to shelf_2 in the bedroom."
