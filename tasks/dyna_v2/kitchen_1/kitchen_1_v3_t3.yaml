include: [_common.yaml]
id: kitchen_1_v3_t3
ego: {position: [0.75, 2.5], heading_deg: 0}
human: {position: [4.0, 0.75], heading_deg: 90}
instructions:
  clear: "Pick up the plate and put it on the counter top next to the microwave, then pick up the butter knife and keep holding it."
  medium: "Could you put the plate on the counter top next to the microwave and then grab the butter knife for me?"
  vague: "The dinner plate should be on the counter next to the microwave. After that I'll need something to spread butter with, so please keep it in hand."
subgoals:
  - [Pick, Plate]
  - [Put, Plate, CounterTop]
  - [Pick, ButterKnife]
targets: {Plate: plate_1, CounterTop: countertop_1, ButterKnife: butterknife_1}
external_agent:
  - trigger: {before_start: true}
    kind: closed_receptacle
    object: plate_1
    actions: [[GoToObject, plate_1], [PickupObject, plate_1], [GoToObject, cabinet_1], [OpenObject, cabinet_1],
              [PutObject, cabinet_1], [CloseObject, cabinet_1]]
    seen_in_expert_run: true
goal:
  - {object: plate_1, "on": CounterTop}
  - {object: butterknife_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Plate]
  - [[GoToObject, cabinet_1], [OpenObject, cabinet_1], [GoToObject, plate_1], [PickupObject, plate_1]]
  # [Put, Plate, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, ButterKnife]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, butterknife_1], [PickupObject, butterknife_1]]
expert_steps: 37
notes: "Place, then hold another (Pick Plate; Put Plate CounterTop; Pick ButterKnife); before the ego starts the human shuts plate_1 away in cabinet_1 (from diningtable_1)."
