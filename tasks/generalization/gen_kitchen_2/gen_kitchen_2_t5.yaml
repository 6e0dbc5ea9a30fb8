include: [_common.yaml]
id: gen_kitchen_2_t5
ego: {position: [4.5, 2.25], heading_deg: 90}
human: {position: [1.5, 1.25], heading_deg: 270}
instructions:
  clear: "Pick up the spoon and put it in the cup, then pick up the knife and put it on the shelf."
  medium: "I need the spoon in the cup and the knife on the shelf, please."
  vague: "Let's tidy up: the spoon I stir my tea with goes in the cup, and the sharp knife belongs on the shelf."
subgoals:
  - [Pick, Spoon]
  - [Put, Spoon, Cup]
  - [Pick, Knife]
  - [Put, Knife, Shelf]
targets: {Spoon: spoon_1, Cup: cup_1, Knife: knife_1, Shelf: shelf_1}
external_agent:
  - trigger: {after_subgoal: 2}
    kind: other_carrier
    object: knife_1
    actions: [[GoToObject, knife_1], [PickupObject, knife_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: false
goal:
  - {object: spoon_1, in: cup_1}
  - {object: knife_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Spoon]
  - [[GoToObject, spoon_1], [PickupObject, spoon_1]]
  # [Put, Spoon, Cup]
  - [[GoToObject, cup_1], [PutObject, cup_1]]
  # [Pick, Knife]
  - [[GoToObject, knife_1], [PickupObject, knife_1]]
  # [Put, Knife, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 72
notes: "Two placements (Pick Spoon; Put Spoon Cup; Pick Knife; Put Knife Shelf); after sub-goal 2 the human moves knife_1 from countertop_1 to sink_1."
