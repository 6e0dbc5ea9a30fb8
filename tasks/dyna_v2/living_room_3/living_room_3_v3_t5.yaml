include: [_common.yaml]
id: living_room_3_v3_t5
ego: {position: [0.5, 3.25], heading_deg: 180}
human: {position: [3.75, 0.75], heading_deg: 90}
instructions:
  clear: "Pick up the watch and put it on the TV stand, then pick up the laptop and put it on the side table next to the house plant."
  medium: "Please move the watch to the TV stand, and after that the laptop to the side table next to the house plant."
  vague: "Let's tidy up: the thing I wear on my wrist goes on the TV stand, and my computer belongs on the side table next to the house plant."
subgoals:
  - [Pick, Watch]
  - [Put, Watch, TVStand]
  - [Pick, Laptop]
  - [Put, Laptop, SideTable]
targets: {Watch: watch_1, TVStand: tvstand_1, Laptop: laptop_1, SideTable: sidetable_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: laptop_1
    actions: [[GoToObject, laptop_1], [PickupObject, laptop_1], [GoToObject, tvstand_1], [PutObject, tvstand_1]]
    seen_in_expert_run: true
goal:
  - {object: watch_1, "on": tvstand_1}
  - {object: laptop_1, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, Watch]
  - [[GoToObject, watch_1], [PickupObject, watch_1]]
  # [Put, Watch, TVStand]
  - [[GoToObject, tvstand_1], [PutObject, tvstand_1]]
  # [Pick, Laptop]
  - [[GoToObject, laptop_1], [PickupObject, laptop_1]]
  # [Put, Laptop, SideTable]
  - [[GoToObject, sidetable_1], [PutObject, sidetable_1]]
expert_steps: 47
notes: "Two placements (Pick Watch; Put Watch TVStand; Pick Laptop; Put Laptop SideTable); after sub-goal 1 the human moves laptop_1 from ottoman_1 to tvstand_1."
