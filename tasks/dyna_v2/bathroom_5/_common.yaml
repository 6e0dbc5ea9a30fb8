# Shared fields of the bathroom_5 tasks (pulled in by each task with include:), drafted by
# hitmem tasks draft bathroom_5 --seed 0 --n 5 --version 3
benchmark_version: 3
scene: bathroom_5
category: bathroom
