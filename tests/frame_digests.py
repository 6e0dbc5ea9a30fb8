"""Digests of the ego camera's depth and segmentation in the benchmark's scenes, to show that a change to how
scenes are built changes no pixel.

``python tests/frame_digests.py --write tests/data/frame_digests.json`` records them (with the GL renderer that
drew them and each scene's body and geom counts); ``tests/test_scenes.py`` recomputes them and compares. Pixels
are only comparable on the same rasteriser, MuJoCo and CPU (its vector extensions change floating-point results),
so the file names them and the tests compare pixels and rows where they match (elsewhere only the counts).

The scenes: the 12 rooms of the Dyna tasks, the 3 hand-made houses and the largest generated house; the poses: 5
reachable cells spread over the floor (every ``len // 5``-th of the sorted reachable cells), each with its own
heading (72 degrees apart) and camera tilt.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

SCENES = ("bathroom_4", "bathroom_5", "bathroom_6", "bedroom_1", "bedroom_2", "bedroom_3", "kitchen_1", "kitchen_2",
          "kitchen_3", "living_room_1", "living_room_2", "living_room_3", "house_2", "house_3", "house_4",
          "house_8r_0")
POSES = 5


def poses(scene) -> list[tuple[float, float, float, float]]:
    """``POSES`` ego poses (x, y, heading, horizon) over the reachable floor of a built scene."""
    grid = scene.grid
    cells = sorted(grid.reachable(grid.cell_of(*scene.spec.ego_spawn[:2])))
    picked = [cells[k * len(cells) // POSES] for k in range(POSES)]
    return [(*grid.center(*c), 72.0 * k, (0.0, 30.0)[k % 2]) for k, c in enumerate(picked)]


def scene_digest(name: str) -> dict:
    """The SHA-256 over the depth and segmentation (object index per pixel) frames at :func:`poses`, and the
    compiled model's body and geom counts."""
    from hitmem_cli.sim.env import DynaEnv

    h = hashlib.sha256()
    with DynaEnv(name, render_rgb=False) as env:
        for pose in poses(env.scene):
            obs, _ = env.reset(options={"ego_pose": pose})
            h.update(obs.depth.tobytes())
            h.update(obs.seg.tobytes())
        model = env.world.model
        return {"sha256": h.hexdigest(), "nbody": int(model.nbody), "ngeom": int(model.ngeom)}


def cpu() -> str:
    """The CPU's model name and its vector extensions that change floating-point results (llvmpipe's code, BLAS
    and torch kernels pick them at run time)."""
    model, flags = "", set()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name" and not model:
                model = value.strip()
            elif key.strip() == "flags" and not flags:
                flags = set(value.split())
    except OSError:
        pass
    return " ".join([model or "unknown", *sorted(flags & {"avx", "avx2", "fma", "avx512f"})])


def renderer() -> dict:
    """What drew the frames: MuJoCo's version, the GL renderer string and the CPU."""
    from hitmem_cli.sim import gl

    gl.configure()  # before mujoco binds a GL backend
    import mujoco

    info = gl.renderer_info()
    return {"mujoco": mujoco.__version__, "gl_renderer": info["renderer"], "gl_version": info["version"],
            "cpu": cpu()}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", type=Path, required=True, help="the JSON file to write")
    args = ap.parse_args(argv)
    record = {"renderer": renderer(), "poses": POSES, "scenes": {}}
    for name in SCENES:
        record["scenes"][name] = scene_digest(name)
        print(name, record["scenes"][name], file=sys.stderr)
    args.write.write_text(json.dumps(record, indent=2) + "\n")


if __name__ == "__main__":
    main()
