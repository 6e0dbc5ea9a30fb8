# Shared fields of the bathroom_3 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: bathroom_3
category: bathroom
