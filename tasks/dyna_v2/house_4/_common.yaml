# Shared fields of the house_4 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft house_4 --seed 0 --n 4 --version 3
benchmark_version: 3
scene: house_4
category: house
