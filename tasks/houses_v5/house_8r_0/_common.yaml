# Shared fields of the house_8r_0 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft house_8r_0 --seed 0 --n 4 --version 5
benchmark_version: 5
scene: house_8r_0
category: house
