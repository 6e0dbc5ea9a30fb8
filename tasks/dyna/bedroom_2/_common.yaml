# Shared fields of the bedroom_2 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: bedroom_2
category: bedroom
