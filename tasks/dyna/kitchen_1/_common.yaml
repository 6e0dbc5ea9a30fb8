# Shared fields of the kitchen_1 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: kitchen_1
category: kitchen
