# Shared fields of the gen_kitchen_2 generalization tasks (paper Table 5; pulled in with include:).
# benchmark_version 2 is this task set (the Dyna tasks are 1). The scene is generated and unseen:
# evaluation only, never used to tune a method.
benchmark_version: 2
scene: gen_kitchen_2
category: kitchen
