# Paper Table 3: the contribution of HitMem's components. Each variant is a set of hitmem parameter overrides that
# turns off one mechanism (methods/retrieval.py, adaptation 12; tests/test_retrieval.py checks each):
# - w/o hierarchical structure (hierarchy: false): a flat memory. One semantic pass over every node (no
#   named-carrier filter, no carriers-then-children traversal); relocation ranks every node as a place to look
#   from, not just carriers. Still on: decay, the trajectory sector, class affinity.
# - w/o decay (lambda_base: 0): activeness is constant (the recency term of S and the ghost down-weighting are
#   gone). Still on: the hierarchy, the trajectory sector (ordered by the sightings' time stamps, Eq. 1's
#   lambda -> 0 limit), class affinity.
# - w/o retrieval strategy and decay (lambda_base: 0, blind_search: true): after a conflict, blind search: the
#   memory's places in a fixed pseudo-random order, each once, until found or out of steps (the paper's "blind
#   global search"). Still on: the hierarchy and the first semantic lookup.
name: components
title: "Component ablation (paper Table 3)"
method: hitmem
tasks: dyna
variants:
  - {name: full}
  - {name: w/o hierarchical structure, set: {hierarchy: false}}
  - {name: w/o decay, set: {lambda_base: 0.0}}
  - {name: w/o retrieval strategy and decay, set: {lambda_base: 0.0, blind_search: true}}
