# Paper Fig. 5: success rate against the number of rooms for several decay rates, with the no-decay line.
# The one-room points are the 60 room tasks, the others the house tasks; rows group by the scene's room count.
name: decay-scale
title: "Decay rate and scale (paper Fig. 5)"
method: hitmem
tasks: dyna,houses
group_by: rooms
variants:
  - {name: "lambda 0.02", set: {lambda_base: 0.02}}
  - {name: "lambda 0.05", set: {lambda_base: 0.05}}
  - {name: "lambda 0.1", set: {lambda_base: 0.1}}
  - {name: "lambda 0.3", set: {lambda_base: 0.3}}
  - {name: no decay, set: {lambda_base: 0.0}}
