# Shared fields of the kitchen_3 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft kitchen_3 --seed 0 --n 5 --version 3
benchmark_version: 3
scene: kitchen_3
category: kitchen
