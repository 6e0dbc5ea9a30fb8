"""What ``hitmem explore`` does: pre-explore a scene, build HitMem's memory from the frames, judge it.

The exploration and the memory see only frames (through perception); the quality figures and the seen-object set
come from ground truth, for evaluation only (``bench/memory_quality.py``).
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from .images import save_png


def explore(scene: str, *, noise: str = "default", out: Path | None = None, seed: int = 0,
            budget: int | None = None) -> dict:
    """Run pre-exploration on ``scene`` with a memory built from its frames; returns the report. ``budget``: the
    exploration's step cap; None: the house set's rule (``bench.protocol.scene_budgets``: 200 steps for a room,
    200 eta for a house)."""
    from .bench.memory_quality import evaluate, seen_objects
    from .bench.protocol import scene_budgets
    from .errors import HitmemError
    from .explore import FrontierExplorer
    from .memory import HierarchicalMemory, MemoryConfig
    from .perception import CARRIER_PROMPT, THETA_SEM, Frame, NoiseConfig, Observer, get_encoder
    from .sim.env import DynaEnv

    if noise not in ("default", "none"):
        raise HitmemError(f"--noise: '{noise}' must be none or default")
    if budget is not None and budget < 1:
        raise HitmemError(f"--budget: {budget} must be at least 1")
    encoder = get_encoder()
    observer = Observer(NoiseConfig.none() if noise == "none" else NoiseConfig.default(), encoder=encoder,
                        rng=np.random.default_rng(seed))
    memory = HierarchicalMemory(MemoryConfig(carrier_embedding=encoder.encode([CARRIER_PROMPT])[0],
                                             theta_sem=THETA_SEM))
    with DynaEnv(scene, render_rgb=False) as env:
        obs, _ = env.reset()
        spawn = env.world.agents["ego"].cell
        seen: set[str] = set()
        perceive_ms, update_ms = [], []

        def on_frame(o) -> None:
            seen.update(seen_objects(o, env.scene.catalog))
            t = time.perf_counter()
            percept = observer.observe(Frame.from_observation(o))
            perceive_ms.append(1e3 * (time.perf_counter() - t))
            update_ms.append(memory.update(percept).ms)

        if budget is None:
            budget = scene_budgets(env.scene).explore_steps
        result = FrontierExplorer(max_steps=budget).run(env, on_frame=on_frame)
        grid = env.scene.grid
        reachable = [grid.center(*c) for c in grid.reachable(spawn)]
        quality = evaluate(memory, env, seen)
        floor_m2 = len(reachable) * grid.step_m ** 2  # the floor the ego can stand on
        report = {
            "scene": env.scene.name, "noise": noise, "seed": seed,
            "budget": budget, "exploration_steps": result.steps, "floor_m2": round(floor_m2, 2),
            "steps_per_m2": round(result.steps / floor_m2, 3) if floor_m2 else None,
            "returned": result.returned, "stop": result.stop_reason,
            "coverage": round(result.coverage(reachable), 4), **quality.to_json(),
            "carriers": len(memory.carriers()), "unassigned": len(memory.unassigned),
            "perception_ms_median": round(statistics.median(perceive_ms), 2) if perceive_ms else 0.0,
            "memory_update_ms_median": round(statistics.median(update_ms), 2) if update_ms else 0.0,
            "frames": len(update_ms),
        }
        if out is not None:
            out = Path(out)
            report["map"] = str(save_png(out / "map.png", draw_map(result, memory)))
    return report


def draw_map(result, memory, px_per_m: int = 60) -> np.ndarray:
    """Top-down picture: the ego map (unknown grey, free white, occupied dark), carrier boxes (blue), carried
    objects (orange dots; red when unassigned), carrier -> carried edges, and the exploration path (green)."""
    from PIL import ImageDraw

    from .methods.hitmem import memory_snapshot
    from .topdown import MapView, draw_nodes, draw_path, role_colour

    view = MapView.of_map(result.ego_map, px_per_m)
    pic = view.occupancy(result.ego_map)
    draw = ImageDraw.Draw(pic)
    draw_nodes(draw, view, memory_snapshot(memory), role_colour)
    draw_path(draw, view, result.path)
    return np.asarray(pic)
