# Shared fields of the bedroom_1 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: bedroom_1
category: bedroom
