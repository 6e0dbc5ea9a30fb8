include: [_common.yaml]
id: kitchen_1_v3_t2
ego: {position: [0.5, 3.0], heading_deg: 270}
human: {position: [3.25, 0.5], heading_deg: 180}
instructions:
  clear: "First pick up the bread and place it on the counter top next to the stove burner. Next, pick up the plate and place it in the cabinet."
  medium: "Could you put the bread on the counter next to the stove burner and the plate in the cabinet?"
  vague: "Before I sit down, I'd like the loaf on the counter next to the stove and the dinner plate in the cabinet."
subgoals:
  - [Pick, Bread]
  - [Put, Bread, CounterTop]
  - [Pick, Plate]
  - [Put, Plate, Cabinet]
targets: {Bread: bread_1, CounterTop: countertop_2, Plate: plate_1, Cabinet: cabinet_1}
external_agent:
  - trigger: {after_subgoal: 1}
    kind: near_original
    object: plate_1
    actions: [[GoToObject, plate_1], [PickupObject, plate_1], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: true
goal:
  - {object: bread_1, "on": CounterTop}
  - {object: plate_1, in: cabinet_1}
expert:  # one block per sub-goal
  # [Pick, Bread]
  - [[GoToObject, bread_1], [PickupObject, bread_1]]
  # [Put, Bread, CounterTop]
  - [[GoToObject, countertop_2], [PutObject, countertop_2]]
  # [Pick, Plate]
  - [[GoToObject, plate_1], [PickupObject, plate_1]]
  # [Put, Plate, Cabinet]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [PutObject, cabinet_1]]
expert_steps: 40
notes: "Two placements (Pick Bread; Put Bread CounterTop; Pick Plate; Put Plate Cabinet); after sub-goal 1 the human shifts plate_1 a short way, from diningtable_1 to shelf_1."
