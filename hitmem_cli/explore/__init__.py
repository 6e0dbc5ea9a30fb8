"""Frontier-based pre-exploration (DESIGN.md, episode step 2): identical for every method, its steps count.

The explorer stands on the ego's side of the honesty line. It may import only what a robot has or pure geometry:
``hitmem_cli.perception.types`` (frames), ``hitmem_cli.sim.actions`` (the ``Action`` record it sends) and
``hitmem_cli.sim.navigation`` (the pure-geometry ``OccupancyGrid``); never the simulator's scene, world, camera
or env internals, and it never reads ground truth. It sees depth, intrinsics and the camera pose of each frame and
its own pose, and acts through ordinary ego actions. ``tests/test_explore.py`` checks the imports.
"""

from .frontier import (
    FREE,
    OCCUPIED,
    UNKNOWN,
    EgoMap,
    ExplorationResult,
    Frontier,
    FrontierExplorer,
    coverage,
    frontiers,
    nav_coverage,
    step_field,
)

__all__ = ["EgoMap", "ExplorationResult", "Frontier", "FrontierExplorer", "coverage", "frontiers", "nav_coverage",
           "step_field", "UNKNOWN", "FREE", "OCCUPIED"]
