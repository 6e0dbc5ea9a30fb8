# Shared fields of the house_2 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft house_2 --seed 0 --n 4 --version 3
benchmark_version: 3
scene: house_2
category: house
