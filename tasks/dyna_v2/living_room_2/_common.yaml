# Shared fields of the living_room_2 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft living_room_2 --seed 0 --n 5 --version 3
benchmark_version: 3
scene: living_room_2
category: living_room
