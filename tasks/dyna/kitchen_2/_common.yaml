# Shared fields of the kitchen_2 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: kitchen_2
category: kitchen
