# Shared fields of the kitchen_1 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft kitchen_1 --seed 0 --n 5 --version 3
benchmark_version: 3
scene: kitchen_1
category: kitchen
