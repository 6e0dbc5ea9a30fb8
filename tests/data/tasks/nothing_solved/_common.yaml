# Shared fields of the house_6r_2 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft house_6r_2 --seed 0 --n 4 --version 5
benchmark_version: 5
scene: house_6r_2
category: house
