# Shared fields of the bathroom_2 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: bathroom_2
category: bathroom
