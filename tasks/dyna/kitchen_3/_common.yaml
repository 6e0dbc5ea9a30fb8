# Shared fields of the kitchen_3 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: kitchen_3
category: kitchen
