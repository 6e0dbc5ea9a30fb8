include: [_common.yaml]
id: kitchen_2_t2
ego: {position: [2.25, 1.0], heading_deg: 90}
human: {position: [5.25, 2.75], heading_deg: 90}
instructions:
  clear: "Take the butter knife and place it on the counter top next to the microwave. After that, pick up the mug and hold on to it."
  medium: "Please set the butter knife on the counter top next to the microwave; after that, I'd like you to hold my mug."
  vague: "Once the little knife for butter is on the counter top next to the microwave, could you hold on to something for my coffee for me?"
subgoals:
  - [Pick, ButterKnife]
  - [Put, ButterKnife, CounterTop]
  - [Pick, Mug]
targets: {ButterKnife: butterknife_1, CounterTop: countertop_1, Mug: mug_1}
external_agent:
  - trigger: {before_start: true}
    kind: moved_receptacle
    object: butterknife_1
    actions: [[GoToObject, plate_2], [PickupObject, plate_2], [GoToObject, shelf_1], [PutObject, shelf_1]]
    seen_in_expert_run: false
goal:
  - {object: butterknife_1, "on": countertop_1}
  - {object: mug_1, held: true}
expert:  # one block per sub-goal
  # [Pick, ButterKnife]
  - [[GoToObject, butterknife_1], [PickupObject, butterknife_1]]
  # [Put, ButterKnife, CounterTop]
  - [[GoToObject, countertop_1], [PutObject, countertop_1]]
  # [Pick, Mug]
  - [[GoToObject, mug_1], [PickupObject, mug_1]]
expert_steps: 27
notes: "Place, then hold another (Pick ButterKnife; Put ButterKnife CounterTop; Pick Mug); before the ego starts the human carries plate_2 (with butterknife_1) from diningtable_1 to shelf_1."
