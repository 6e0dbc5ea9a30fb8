include: [_common.yaml]
id: house_6r_1_v4_t4
ego: {position: [5.25, 0.75], heading_deg: 180}
human: {position: [1.5, 8.25], heading_deg: 180}
instructions:
  clear: "Pick up the spoon and put it on the counter top next to the microwave in the kitchen, then pick up the fork from the pan in the kitchen and put it on the shelf next to the sofa in the living room."
  medium: "I need the spoon on the counter top next to the microwave in the kitchen and the fork from the pan in the kitchen on the shelf next to the sofa in the living room, please."
  vague: "Let's tidy up: the spoon I stir my tea with goes on the counter top next to the microwave in the kitchen, and the fork I eat with from the pan belongs on the shelf next to the couch in the living room."
subgoals:
  - [Pick, Spoon]
  - [Put, Spoon, CounterTop]
  - [Pick, Fork]
  - [Put, Fork, Shelf]
targets: {Spoon: spoon_1, CounterTop: countertop_1, Fork: fork_2, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: near_original
    object: spoon_1
    actions: [[GoToObject, spoon_1], [PickupObject, spoon_1], [GoToObject, cabinet_2], [OpenObject, cabinet_2],
              [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: false
  - trigger: {at_step: 23}
    kind: moved_receptacle
    object: fork_2
    actions: [[GoToObject, pan_1], [PickupObject, pan_1], [GoToObject, countertop_2], [PutObject, countertop_2]]
    seen_in_expert_run: true
goal:
  - {object: spoon_1, "on": CounterTop}
  - {object: fork_2, "on": Shelf}
expert:  # one block per sub-goal
  # [Pick, Spoon]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, spoon_1], [PickupObject, spoon_1]]
  # [Put, Spoon, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, Fork]
  - [[GoToObject, fork_2], [PickupObject, fork_2]]
  # [Put, Fork, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 94
notes: "Two placements (Pick Spoon; Put Spoon CounterTop; Pick Fork; Put Fork Shelf); before the ego starts the human shifts spoon_1 a short way, from countertop_2 to cabinet_2; at ego step 23 the human carries pan_1 (with fork_2) from shelf_2 to countertop_2."
