include: [_common.yaml]
id: house_2_v3_t3
ego: {position: [3.25, 2.75], heading_deg: 0}
human: {position: [7.25, 0.75], heading_deg: 90}
instructions:
  clear: "Take the watch and place it on the TV stand. After that, pick up the statue and hold on to it."
  medium: "Could you put my watch on the TV stand and then grab the statue for me?"
  vague: "The thing I wear on my wrist should be on the TV stand. After that I'll need a small sculpture, so please keep it in hand."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, TVStand]
  - [Pick, Statue]
targets: {Watch: watch_1, TVStand: tvstand_1, Statue: statue_1}
external_agent:
  - trigger: {before_start: true}
    kind: other_room
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, countertop_3], [PutObject, countertop_3]]
    seen_in_expert_run: true
goal:
  - {object: watch_1, "on": tvstand_1}
  - {object: statue_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
expert_steps: 42
notes: "Place, then hold another (Pick Watch; Put Watch TVStand; Pick Statue); before the ego starts the human carries watch_1 from sidetable_2 in the living room to countertop_3 in the kitchen."
