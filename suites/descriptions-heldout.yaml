# Paper Table 6 on wordings the planner was not written against: HitMem with the rule planner on the test half of
# the held-out wordings (wordings/heldout/, bench.heldout: 36 Dyna v2 tasks whose wordings were never read while
# the grammar was developed), each author's medium and vague wording beside the task files' own (in-sample: the
# grammar was written with them in view) and the gold sub-goals. The paired tables compare each held-out row with
# the task files' own wording at the same level, the others with the in-sample clear row.
name: descriptions-heldout
title: "Instruction wording, held-out wordings (paper Table 6)"
method: hitmem
tasks: heldout-test
variants:
  - {name: rule / clear, planner: rule, instructions: clear}
  - {name: rule / medium, planner: rule, instructions: medium}
  - {name: rule / vague, planner: rule, instructions: vague}
  - {name: rule / medium (author_a), planner: rule, instructions: medium, wordings: author_a,
     compare_to: rule / medium}
  - {name: rule / medium (author_b), planner: rule, instructions: medium, wordings: author_b,
     compare_to: rule / medium}
  - {name: rule / vague (author_a), planner: rule, instructions: vague, wordings: author_a,
     compare_to: rule / vague}
  - {name: rule / vague (author_b), planner: rule, instructions: vague, wordings: author_b,
     compare_to: rule / vague}
  - {name: oracle / clear, planner: oracle, instructions: clear}
