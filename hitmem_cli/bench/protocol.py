"""An episode's two step budgets, by benchmark version: the pre-exploration budget and the ego's step limit.

What the paper fixes: "we enforce a strict maximum limit of 500 steps" on the task's execution (its single rooms,
AI2-THOR), and a pre-exploration that runs to "completion" and returns to the spawn, its steps counted in the
step cost (supplementary, "Pre-exploration"; SPL here) but not in the 500. It gives no budget for its multi-room
study (Fig. 5, RoboTHOR).

What this project chose:

* Benchmark versions 1-3 (the room tasks, the three hand-made houses, the generalization set, Dyna v2): 200
  pre-exploration steps (a room's frontier exploration ends in 46-136 steps) and 500 execution steps, as they
  landed; they stay so, or the committed rows would no longer replay.
* Version 4 (:data:`DYNA_HOUSES`, the generated house set ``tasks/houses/``): both scale with the house, by the
  memory's own scene factor over the floor the ego can stand on, eta = max(1, floor / 20 m2)
  (``memory.decay.eta``, S_ref about one AI2-THOR room): ``200 eta`` and ``500 eta`` steps. The same steps per
  square metre as a one-room task, so a house is not harder only because the clock is shorter. An 8-room house has
  96-106 m2 of floor (eta 4.8-5.3: 963-1,057 and 2,400-2,650 steps); its frontier exploration ends and returns in
  482-666 steps, so the budget is a cap that is not reached (``benchmarks/bench_explore.py``; BENCHMARKS.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .spec import DYNA_HOUSES

EXPLORE_STEPS = 200  # pre-exploration budget of one room (versions 1-3: every scene)
STEP_LIMIT = 500  # the paper's execution limit (versions 1-3: every scene)


@dataclass(frozen=True)
class Budgets:
    explore_steps: int
    max_steps: int


def scale_factor(scene) -> float:
    """eta over the scene's reachable floor (m2): 1 for any room this project has, 1.4-5.2 for the houses."""
    from ..memory.decay import eta  # here: the memory package costs 0.4 s to import, episodes need not pay it

    return eta(scene.floor_m2())


def scene_budgets(scene) -> Budgets:
    """The budgets version 4 gives a scene (``hitmem explore`` uses its exploration budget)."""
    f = scale_factor(scene)
    return Budgets(math.ceil(EXPLORE_STEPS * f), math.ceil(STEP_LIMIT * f))


def budgets(task, scene) -> Budgets:
    """The budgets of ``task`` on ``scene``: fixed below version 4, scaled with the floor from it on."""
    if task.benchmark_version < DYNA_HOUSES:
        return Budgets(EXPLORE_STEPS, STEP_LIMIT)
    return scene_budgets(scene)
