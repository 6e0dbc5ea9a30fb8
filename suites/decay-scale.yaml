# Paper Fig. 5: success rate against the number of rooms for several fixed decay rates, with the no-decay line and
# HitMem's scale-adaptive rate (lambda_base / eta, eta = max(1, mapped area / 20 m2): the paper's method).
# The paper's figure is not in its source (an empty \includegraphics), so its lambda values are unknown; these
# span 0.02-0.3 around the paper's lambda_base of 0.1. The fixed rates switch eta off (scale_decay: false).
# The one-room points are Dyna v2's 60 room tasks, the others the generated house set (tasks/houses_v5/, 2-8 rooms;
# its first draft, --tasks houses-v4, made results/houses/ablate/);
# rows group by the scene's room count (corridors not counted).
name: decay-scale
title: "Decay rate and scale (paper Fig. 5)"
method: hitmem
tasks: "kitchen_*_v3_*,living_room_*_v3_*,bedroom_*_v3_*,bathroom_*_v3_*,houses"
group_by: rooms
variants:
  - {name: "lambda 0.02", set: {lambda_base: 0.02, scale_decay: false}}
  - {name: "lambda 0.05", set: {lambda_base: 0.05, scale_decay: false}}
  - {name: "lambda 0.1", set: {lambda_base: 0.1, scale_decay: false}}
  - {name: "lambda 0.3", set: {lambda_base: 0.3, scale_decay: false}}
  - {name: no decay, set: {lambda_base: 0.0}}
  - {name: "adaptive (0.1 / eta)", set: {lambda_base: 0.1}}
compare_to: "adaptive (0.1 / eta)"
