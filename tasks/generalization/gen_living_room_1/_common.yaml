# Shared fields of the gen_living_room_1 generalization tasks (paper Table 5; pulled in with include:).
# benchmark_version 2 is this task set (the Dyna tasks are 1). The scene is generated and unseen:
# evaluation only, never used to tune a method.
benchmark_version: 2
scene: gen_living_room_1
category: living_room
