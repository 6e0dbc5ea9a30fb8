# Paper Table 3: the contribution of HitMem's components. Each variant is a set of hitmem parameter overrides; what
# each turns off, and what stays on:
# - w/o hierarchical structure (hierarchy: false): the named-carrier filter of the semantic query is off (the query
#   no longer restricts to the carrier the instruction names). Still on: the carrier-first traversal, the
#   carrier-based relocation list. (The paper's form, a flat query over all nodes with no carrier-based relocation,
#   is not built yet: issue 18, item 5.)
# - w/o decay (lambda_base: 0): activeness is constant (the recency term of S and the ghost down-weighting are
#   gone); the trajectory stage stays on, ordered by the sightings' time stamps (methods/retrieval.py, adaptation
#   6). Still on: trajectory, sector, class affinity.
# - w/o retrieval strategy and decay (lambda_base: 0, affinity: false, trajectory: false): no decay, no trajectory
#   sector, no affinity order: after a conflict the remaining carriers nearest first. (The paper's form, blind
#   global exploration until found or out of steps, is not built yet: issue 18, item 5.)
name: components
title: "Component ablation (paper Table 3)"
method: hitmem
tasks: dyna
variants:
  - {name: full}
  - {name: w/o hierarchical structure, set: {hierarchy: false}}
  - {name: w/o decay, set: {lambda_base: 0.0}}
  - {name: w/o retrieval strategy and decay, set: {lambda_base: 0.0, affinity: false, trajectory: false}}
