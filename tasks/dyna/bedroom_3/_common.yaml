# Shared fields of the bedroom_3 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: bedroom_3
category: bedroom
