include: [_common.yaml]
id: kitchen_2_v3_t3
ego: {position: [2.25, 1.75], heading_deg: 0}
human: {position: [4.25, 2.75], heading_deg: 180}
instructions:
  clear: "First pick up the kettle and place it on the dining table. Next, pick up the pan and place it on the shelf."
  medium: "Could you put the kettle on the dining table and the pan on the shelf?"
  vague: "Let's tidy up: the thing I boil water in goes on the dining table, and the frying pan belongs on the shelf."
subgoals:
  - [Pick, Kettle]
  - [Put, Kettle, DiningTable]
  - [Pick, Pan]
  - [Put, Pan, Shelf]
targets: {Kettle: kettle_1, DiningTable: diningtable_1, Pan: pan_1, Shelf: shelf_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: kettle_1
    actions: [[GoToObject, kettle_1], [PickupObject, kettle_1], [GoToObject, cabinet_2], [OpenObject, cabinet_2],
              [PutObject, cabinet_2], [CloseObject, cabinet_2]]
    seen_in_expert_run: true
goal:
  - {object: kettle_1, "on": diningtable_1}
  - {object: pan_1, "on": shelf_1}
expert:  # one block per sub-goal
  # [Pick, Kettle]
  - [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, kettle_1], [PickupObject, kettle_1]]
  # [Put, Kettle, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
  # [Pick, Pan]
  - [[GoToObject, pan_1], [PickupObject, pan_1]]
  # [Put, Pan, Shelf]
  - [[GoToObject, shelf_1], [PutObject, shelf_1]]
expert_steps: 36
notes: "Two placements (Pick Kettle; Put Kettle DiningTable; Pick Pan; Put Pan Shelf); before the ego starts the human shuts kettle_1 away in cabinet_2 (from stove_1)."
