include: [_common.yaml]
id: house_4r_2_v4_t3
ego: {position: [5.25, 3.5], heading_deg: 180}
human: {position: [2.75, 6.5], heading_deg: 90}
instructions:
  clear: "Pick up the apple and put it in the bowl, then pick up the bowl and put it on the desk."
  medium: "Please put the apple in the bowl, and then move the bowl to the desk."
  vague: "I'm done with the fruit I bought for now. Keep it in the bowl, and I'd like the bowl on the desk."
subgoals:
  - [Pick, Apple]
  - [Put, Apple, Bowl]
  - [Pick, Bowl]
  - [Put, Bowl, Desk]
targets: {Bowl: bowl_1, Apple: apple_1, Desk: desk_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: apple_1
    actions: [[GoToObject, apple_1], [PickupObject, apple_1], [GoToObject, sink_2], [PutObject, sink_2]]
    seen_in_expert_run: false
goal:
  - {object: apple_1, in: bowl_1}
  - {object: bowl_1, "on": desk_1}
expert:  # one block per sub-goal
  # [Pick, Apple]
  - [[GoToObject, apple_1], [PickupObject, apple_1]]
  # [Put, Apple, Bowl]
  - [[GoToObject, bowl_1], [PutObject, bowl_1]]
  # [Pick, Bowl]
  - [[GoToObject, bowl_1], [PickupObject, bowl_1]]
  # [Put, Bowl, Desk]
  - [[GoToObject, desk_1], [PutObject, desk_1]]
expert_steps: 109
notes: "Nest into a movable receptacle and carry it (Pick Apple; Put Apple Bowl; Pick Bowl; Put Bowl Desk); before the ego starts the human carries apple_1 from countertop_1 in the kitchen to sink_2 in the bathroom."
