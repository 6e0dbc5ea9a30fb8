# shared part of the kitchen_1 test tasks (include: inheritance)
benchmark_version: 1
scene: kitchen_1
category: kitchen
