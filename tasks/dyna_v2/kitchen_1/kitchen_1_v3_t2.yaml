include: [_common.yaml]
id: kitchen_1_v3_t2
ego: {position: [0.25, 2.5], heading_deg: 0}
human: {position: [3.5, 1.5], heading_deg: 180}
instructions:
  clear: "First pick up the spoon and place it on the counter top next to the stove burner. Next, pick up the mug and place it on the shelf."
  medium: "Could you put the spoon on the counter next to the stove and the mug on the shelf?"
  vague: "Let's tidy up: the spoon I stir my tea with goes on the counter top next to the stove burner, and my coffee mug belongs on the shelf."
subgoals:
  - [Pick, Spoon]
  - [Put, Spoon, CounterTop]
  - [Pick, Mug]
  - [Put, Mug, Shelf]
targets: {Spoon: spoon_1, CounterTop: countertop_2, Mug: mug_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: spoon_1
    actions: [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, spoon_1], [PickupObject, spoon_1],
              [GoToObject, drawer_1], [CloseObject, drawer_1], [GoToObject, cabinet_1], [OpenObject, cabinet_1],
              [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
  - trigger: {after_subgoal: 2}
    kind: near_original
    object: mug_1
    actions: [[GoToObject, mug_1], [PickupObject, mug_1], [GoToObject, cabinet_1], [PutObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: spoon_1, "on": CounterTop}
  - {object: mug_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Spoon]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, spoon_1], [PickupObject, spoon_1]]
  # [Put, Spoon, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
  # [Put, Mug, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 55
notes: "Two placements (Pick Spoon; Put Spoon CounterTop; Pick Mug; Put Mug Shelf); before the ego starts the human shuts spoon_1 away in cabinet_1 (from drawer_1); after sub-goal 2 the human shifts mug_1 a short way, from coffeemachine_1 to cabinet_1."
