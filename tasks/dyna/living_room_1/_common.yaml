# Shared fields of the living_room_1 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: living_room_1
category: living_room
