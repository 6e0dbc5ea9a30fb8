include: [_common.yaml]
id: kitchen_1_v3_t5
ego: {position: [1.25, 2.25], heading_deg: 270}
human: {position: [3.25, 0.5], heading_deg: 270}
instructions:
  clear: "First pick up the kettle and place it on the shelf. Next, pick up the spoon and place it in the mug."
  medium: "Please move the kettle to the shelf, and after that the spoon to the mug."
  vague: "Let's tidy up: the thing I boil water in goes on the shelf, and the spoon I stir my tea with belongs in the mug."
subgoals:
  - [Pick, Kettle]
  - [Put, Kettle, Shelf]
  - [Pick, Spoon]
  - [Put, Spoon, Mug]
targets: {Kettle: kettle_1, Shelf: shelf_1, Spoon: spoon_1, Mug: mug_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: other_carrier
    object: spoon_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, spoon_1], [PickupObject, spoon_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, countertop_3], [PutObject, countertop_3]]
    seen_in_expert_run: true
goal:
  - {object: kettle_1, "on": shelf_1}
  - {object: spoon_1, in: mug_1}
expert:  # one block per sub-goal
  # [Pick, Kettle]
  - [[GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Spoon]
  - [[GoToObject, spoon_1], [PickupObject, spoon_1]]
  # [Put, Spoon, Mug]
  - [[GoToObject, mug_1], [PutObject, mug_1]]
expert_steps: 38
notes: "Two placements (Pick Kettle; Put Kettle Shelf; Pick Spoon; Put Spoon Mug); after sub-goal 1 the human moves spoon_1 from drawer_1 to countertop_3."
