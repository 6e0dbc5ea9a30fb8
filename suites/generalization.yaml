# Paper Table 5: zero-shot generalization. The three methods on the 40 tasks over the 8 generated (unseen) rooms,
# each task with a mid-task relocation of a later sub-goal's target to another valid receptacle. These scenes and
# tasks are for evaluation only: no method parameter is tuned on them.
name: generalization
title: "Generalization to unseen scenes (paper Table 5)"
method: hitmem
tasks: generalization
variants:
  - {name: DovSG, method: dovsg}
  - {name: DynaMem, method: dynamem}
  - {name: HitMem, method: hitmem}
