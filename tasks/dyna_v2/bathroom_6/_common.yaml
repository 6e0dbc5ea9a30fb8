# Shared fields of the bathroom_6 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft bathroom_6 --seed 0 --n 5 --version 3
benchmark_version: 3
scene: bathroom_6
category: bathroom
