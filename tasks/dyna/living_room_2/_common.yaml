# Shared fields of the living_room_2 Dyna tasks (pulled in by each task with include:).
benchmark_version: 1
scene: living_room_2
category: living_room
