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


def explore(scene: str, *, noise: str = "default", out: Path | None = None, seed: int = 0) -> dict:
    """Run pre-exploration on ``scene`` with a memory built from its frames; returns the report."""
    from .bench.memory_quality import evaluate, seen_objects
    from .errors import HitmemError
    from .explore import FrontierExplorer
    from .memory import HierarchicalMemory, MemoryConfig
    from .perception import CARRIER_PROMPT, THETA_SEM, Frame, NoiseConfig, Observer, get_encoder
    from .sim.env import DynaEnv

    if noise not in ("default", "none"):
        raise HitmemError(f"--noise: '{noise}' must be none or default")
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

        result = FrontierExplorer().run(env, on_frame=on_frame)
        grid = env.scene.grid
        reachable = [grid.center(*c) for c in grid.reachable(spawn)]
        quality = evaluate(memory, env, seen)
        report = {
            "scene": env.scene.name, "noise": noise, "seed": seed,
            "exploration_steps": result.steps, "returned": result.returned, "stop": result.stop_reason,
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
    from PIL import Image, ImageDraw

    from .explore import FREE, OCCUPIED

    m = result.ego_map
    st = m.state
    img = np.full((*st.shape, 3), 170, np.uint8)
    img[st == FREE] = 250
    img[st == OCCUPIED] = 60
    img = np.flipud(np.transpose(img, (1, 0, 2)))  # rows: +y up
    scale = px_per_m * m.cell_m
    pic = Image.fromarray(img).resize((max(1, int(img.shape[1] * scale)), max(1, int(img.shape[0] * scale))),
                                      Image.NEAREST)
    draw = ImageDraw.Draw(pic)
    ny = st.shape[1]

    def px(x: float, y: float) -> tuple[float, float]:
        i, j = (x - m.x0) / m.cell_m + 0.5, (y - m.y0) / m.cell_m + 0.5
        return i * scale, (ny - j) * scale

    for n in memory.carriers():
        (x0, y0), (x1, y1) = px(*n.bbox_min[:2]), px(*n.bbox_max[:2])
        draw.rectangle([min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)], outline=(40, 90, 220), width=2)
    for n in memory.objects():
        p = px(*n.position[:2])
        parent = memory.parent(n.id)
        if parent is not None:
            draw.line([p, px(*parent.position[:2])], fill=(90, 90, 200), width=1)
        col = (240, 140, 20) if parent is not None else (220, 30, 30)
        draw.ellipse([p[0] - 3, p[1] - 3, p[0] + 3, p[1] + 3], fill=col)
    if len(result.path) > 1:
        draw.line([px(x, y) for x, y in result.path], fill=(20, 160, 60), width=2)
    return np.asarray(pic)
