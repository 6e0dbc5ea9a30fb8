"""Rendering and ego-step throughput at 400x400, one scene per category (``make bench``).

For each scene: its geom count and build time (median of 3 ``load_scene``); frames per second of raw
``mujoco.Renderer`` (RGB, depth, segmentation, and all three as three passes), of our renderer (RGB pass; the one
depth + segmentation pass; all three), and the ego step rate (an action, then RGB + depth + segmentation), with
its ratio to raw all-three fps. Every column cycles the ego through the same four headings at its spawn point (the
ego step column by RotateLeft), so all see the same views. Medians over repeats, with a pool worker's thread
settings (``worker_init``); nothing here asserts a time.
Usage: python benchmarks/bench_sim.py [--repeats 5] [--frames 40] [SCENE ...]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

from hitmem_cli.bench.executors import worker_init
from hitmem_cli.sim import gl

worker_init()  # a pool worker's thread settings (llvmpipe rasterizes in the calling thread), as in hitmem run
gl.configure()

import mujoco  # noqa: E402

from hitmem_cli.sim.actions import Action  # noqa: E402
from hitmem_cli.sim.camera import Renderer  # noqa: E402
from hitmem_cli.sim.env import DynaEnv  # noqa: E402
from hitmem_cli.sim.scene import EGO_CAMERA, load_scene  # noqa: E402

DEFAULT = ["kitchen_1", "living_room_1", "bedroom_1", "bathroom_1", "house_4"]


def _rate(fn, frames: int, repeats: int, turn=None) -> float:
    """Median calls per second of ``fn``; ``turn(k)`` (untimed) sets the k-th view before each call."""
    fn()  # warm up
    rates = []
    for _ in range(repeats):
        spent = 0.0
        for k in range(frames):
            if turn is not None:
                turn(k)
            t = time.perf_counter()
            fn()
            spent += time.perf_counter() - t
        rates.append(frames / spent)
    return statistics.median(rates)


def _render_pass(raw: mujoco.Renderer, depth: bool = False, seg: bool = False):
    raw.disable_depth_rendering()
    raw.disable_segmentation_rendering()
    if depth:
        raw.enable_depth_rendering()
    if seg:
        raw.enable_segmentation_rendering()
    return raw.render()


def raw_all3_fps(env, frames: int, repeats: int) -> float:
    """Raw ``mujoco.Renderer`` fps for RGB, depth and segmentation as three passes, cycling the ego through the
    four headings at its current cell (restored after)."""
    return _raw_fps(env, ((False, False), (True, False), (False, True)), frames, repeats)


def raw_depth_seg_s(env, frames: int, repeats: int) -> float:
    """Seconds per frame of what an episode's tick needs from raw ``mujoco.Renderer``: a depth pass and a
    segmentation pass (two passes: it draws one at a time), over the same four headings: the physical limit an
    episode's rendered frames are measured against (``bench_run.py``)."""
    return 1.0 / _raw_fps(env, ((True, False), (False, True)), frames, repeats)


def _raw_fps(env, passes, frames: int, repeats: int) -> float:
    m, d = env.world.model, env.world.data
    ego = env.world.agents["ego"]
    cell, heading = ego.cell, ego.heading

    def turn(k: int) -> None:
        env.world.set_agent("ego", cell, 90 * ((k + 1) % 4))

    with mujoco.Renderer(m, 400, 400) as raw:
        def frame():
            raw.update_scene(d, EGO_CAMERA)
            for depth, seg in passes:
                _render_pass(raw, depth, seg)

        fps = _rate(frame, frames, repeats, turn)
    env.world.set_agent("ego", cell, heading)
    return fps


def bench_scene(name: str, frames: int, repeats: int) -> dict[str, float]:
    builds = []
    for _ in range(3):  # the scene's build: YAML to the composed model (dm_control.mjcf) compiled by MuJoCo
        t0 = time.perf_counter()
        scene = load_scene(name)
        builds.append(time.perf_counter() - t0)
    env = DynaEnv(scene)
    env.reset()
    m, d = env.world.model, env.world.data
    cell = env.world.agents["ego"].cell
    out = {"geoms": m.ngeom, "build_s": statistics.median(builds)}

    def turn(k: int) -> None:
        env.world.set_agent("ego", cell, 90 * ((k + 1) % 4))
    with mujoco.Renderer(m, 400, 400) as raw:
        raw.update_scene(d, EGO_CAMERA)

        def one(**kw):
            raw.update_scene(d, EGO_CAMERA)
            _render_pass(raw, **kw)

        out["raw_rgb"] = _rate(lambda: one(), frames, repeats, turn)
        out["raw_depth"] = _rate(lambda: one(depth=True), frames, repeats, turn)
        out["raw_seg"] = _rate(lambda: one(seg=True), frames, repeats, turn)
    out["raw_all3"] = raw_all3_fps(env, frames, repeats)
    r: Renderer = env._renderer
    out["rgb"] = _rate(lambda: r.render(d, rgb=True, depth=False, seg=False), frames, repeats, turn)
    out["depth+seg"] = _rate(lambda: r.render(d, rgb=False), frames, repeats, turn)
    out["all3"] = _rate(lambda: r.render(d), frames, repeats, turn)
    turn(-1)  # back to heading 0; RotateLeft then walks the same four headings
    out["ego_step"] = _rate(lambda: env.step(Action("RotateLeft")), frames, repeats)
    out["ratio"] = out["ego_step"] / out["raw_all3"]
    env.close()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("scenes", nargs="*", default=DEFAULT)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--json", type=Path, help="also write the figures here")
    args = ap.parse_args()
    out = {}
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"MUJOCO_GL={os.environ.get('MUJOCO_GL')}, mujoco {mujoco.__version__}")
    cols = ["geoms", "build_s", "raw_rgb", "raw_depth", "raw_seg", "raw_all3", "rgb", "depth+seg", "all3",
            "ego_step", "ratio"]
    print("fps at 400x400, median of", args.repeats, "repeats x", args.frames, "frames")
    print(f"{'scene':<15}" + "".join(f"{c:>11}" for c in cols))
    for name in args.scenes:
        row = out[name] = bench_scene(name, args.frames, args.repeats)
        print(f"{name:<15}" + "".join(f"{row[c]:>11.2f}" if c in ("ratio", "build_s") else f"{row[c]:>11.0f}"
                                      for c in cols),
              flush=True)
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
