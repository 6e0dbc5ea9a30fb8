include: [_common.yaml]
id: house_2r_0_v5_t4
ego: {position: [0.5, 2.0], heading_deg: 0}
human: {position: [11.25, 2.5], heading_deg: 270}
instructions:
  clear: "Pick up the vase and put it on the dining table, then pick up the spoon and keep holding it."
  medium: "Please set the vase on the dining table; after that, I'd like you to hold the spoon."
  vague: "The flower vase should be on the dining table. After that I'll need something to stir my tea with, so please keep it in hand."
subgoals:
  - [Pick, Vase]
  - [Put, Vase, DiningTable]
  - [Pick, Spoon]
targets: {Vase: vase_1, DiningTable: diningtable_1, Spoon: spoon_1}
external_agent:
  - trigger: {at_step: 11}
    kind: closed_receptacle
    object: spoon_1
    actions: [[GoToObject, cabinet_2], [OpenObject, cabinet_2], [GoToObject, spoon_1], [PickupObject, spoon_1],
              [GoToObject, cabinet_2], [CloseObject, cabinet_2], [GoToObject, drawer_1], [OpenObject, drawer_1],
              [PutObject, drawer_1], [CloseObject, drawer_1]]
    seen_in_expert_run: false
goal:
  - {object: vase_1, "on": diningtable_1}
  - {object: spoon_1, held: true}
expert:  # one block per sub-goal
  # [Pick, Vase]
  - [[GoToObject, vase_1], [PickupObject, vase_1]]
  # [Put, Vase, DiningTable]
  - [[GoToObject, diningtable_1], [PutObject, diningtable_1]]
  # [Pick, Spoon]
  - [[GoToObject, drawer_1], [OpenObject, drawer_1], [GoToObject, spoon_1], [PickupObject, spoon_1]]
expert_steps: 51
notes: "Place, then hold another (Pick Vase; Put Vase DiningTable; Pick Spoon); at ego step 11 the human shuts spoon_1 away in drawer_1 (from mug_1)."
