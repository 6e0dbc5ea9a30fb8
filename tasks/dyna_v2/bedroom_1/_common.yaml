# Shared fields of the bedroom_1 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft bedroom_1 --seed 0 --n 5 --version 3
benchmark_version: 3
scene: bedroom_1
category: bedroom
