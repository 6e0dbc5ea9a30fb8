include: [_common.yaml]
id: house_2r_2_v4_t4
ego: {position: [5.0, 2.5], heading_deg: 270}
human: {position: [7.0, 0.5], heading_deg: 90}
instructions:
  clear: "First pick up the vase and place it on the shelf next to the dresser in the living room. Next, pick up the spoon from the mug in the kitchen and place it on the side table next to the coffee table in the living room."
  medium: "I need the vase on the shelf next to the dresser in the living room and the spoon from the mug in the kitchen on the side table next to the coffee table in the living room, please."
  vague: "Let's tidy up: the flower vase goes on the shelf next to the dresser in the living room, and the spoon I stir my tea with from the mug belongs on the side table next to the coffee table in the living room."
subgoals:
  - [Pick, Vase]
  - [Put, Vase, Shelf]
  - [Pick, Spoon]
  - [Put, Spoon, SideTable]
targets: {Vase: vase_1, Shelf: shelf_1, Spoon: spoon_2, SideTable: sidetable_2}
external_agent:
  - trigger: {at_step: 25}
    kind: moved_receptacle
    object: spoon_2
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, sink_1], [PutObject, sink_1]]
    seen_in_expert_run: true
goal:
  - {object: vase_1, "on": Shelf}
  - {object: spoon_2, "on": SideTable}
expert:  # one block per sub-goal
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
  # [Pick, Spoon]
  - [[GoToObject, spoon_2], [PickupObject, spoon_2]]
  # [Put, Spoon, SideTable]
  - [[GoToObject, sidetable_2], [PutObject, sidetable_2]]
expert_steps: 100
notes: "Two placements (Pick Vase; Put Vase Shelf; Pick Spoon; Put Spoon SideTable); at ego step 25 the human carries mug_1 (with spoon_2) from shelf_2 to sink_1."
