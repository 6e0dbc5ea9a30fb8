include: [_common.yaml]
id: living_room_3_v3_t5
ego: {position: [1.0, 3.75], heading_deg: 0}
human: {position: [4.0, 1.25], heading_deg: 90}
instructions:
  clear: "Pick up the statue and put it on the side table next to the painting, then pick up the watch and put it on the ottoman."
  medium: "I need the statue on the side table next to the painting and my watch on the ottoman, please."
  vague: "Things are all over the place in the living room. The little sculpture should be on the side table next to the painting, and I'd like the thing I wear on my wrist on the ottoman too."
subgoals:
  - [Pick, Statue]
  - [Put, Statue, SideTable]
  - [Pick, Watch]
  - [Put, Watch, Ottoman]
targets: {Statue: statue_1, SideTable: sidetable_2, Watch: watch_1, Ottoman: ottoman_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: watch_1
    actions: [[GoToObject, watch_1], [PickupObject, watch_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: true
goal:
  - {object: statue_1, "on": SideTable}
  - {object: watch_1, "on": ottoman_1}
expert:  # one block per sub-goal
  # [Pick, Statue]
  - [[GoToObject, statue_1], [PickupObject, statue_1]]
  # [Put, Statue, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, Ottoman]
  - [[GoToObject, ottoman_1], [PutObject, ottoman_1]]
expert_steps: 38
notes: "Two placements (Pick Statue; Put Statue SideTable; Pick Watch; Put Watch Ottoman); after sub-goal 1 the human moves watch_1 from dresser_1 to tvstand_1."
