# Shared fields of the living_room_3 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: living_room_3
category: living_room
