include: [_kitchen_1.yaml]
id: kitchen_1_bread
instructions: {clear: Pick up the bread and put it on the dining table., medium: 'Could you bring the bread over
    to the dining table?', vague: 'I''d like to eat at the table, please bring me something to eat.'}
subgoals:
- [Pick, Bread]
- [Put, Bread, DiningTable]
targets: {Bread: bread_1, DiningTable: diningtable_1}
external_agent:
- trigger: {before_start: true}
  kind: other_carrier
  object: bread_1
  actions:
  - [GoToObject, bread_1]
  - [PickupObject, bread_1]
  - [GoToObject, countertop_3]
  - [PutObject, countertop_3]
goal:
- {object: bread_1, 'on': diningtable_1}
expert:
- - [GoToObject, bread_1]
  - [PickupObject, bread_1]
- - [GoToObject, diningtable_1]
  - [PutObject, diningtable_1]
expert_steps: 16
