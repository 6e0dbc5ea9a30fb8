# Shared fields of the bathroom_1 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: bathroom_1
category: bathroom
