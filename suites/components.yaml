# Paper Table 3: the contribution of HitMem's components. Each variant is a set of hitmem parameter overrides.
name: components
title: "Component ablation (paper Table 3)"
method: hitmem
tasks: dyna
variants:
  - {name: full}
  - {name: w/o hierarchical structure, set: {hierarchy: false}}
  - {name: w/o decay, set: {lambda_base: 0.0}}
  - {name: w/o retrieval strategy and decay, set: {lambda_base: 0.0, affinity: false, trajectory: false}}
