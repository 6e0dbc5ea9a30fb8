"""Render single assets for eyeballing: ``python -m hitmem_cli.sim.preview Mug Bowl --out /tmp/prev``.

Each category is drawn alone on a grey floor from the front-right, with its receptacle surfaces as thin green
slabs and openables shown open when ``--open`` is given. A developer tool, not part of the benchmark.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

from ..vocabulary import CATEGORIES  # noqa: E402
from .assets import build  # noqa: E402
from .mjcf import attach_asset, compile_root, new_root  # noqa: E402


def render_asset(name: str, *, open_joints: bool = False, size: int = 400) -> np.ndarray:
    model = build(name)
    root = new_root(f"preview_{name}", width=size, height=size)
    root.worldbody.add("geom", name="floor", type="plane", size=[5, 5, 0.1], rgba=[0.5, 0.5, 0.5, 1])
    root.worldbody.add("light", pos=[1, -2, 3], dir=[-0.3, 0.6, -1], castshadow=False)
    added = attach_asset(root, model, name, (0, 0, 0))
    for link, s in model.surfaces():
        base = np.array(link.pos) + np.array(s.center)
        root.worldbody.add("geom", type="box", pos=list(base + [0, 0, 0.002]),
                           size=[s.half_extent_m[0], s.half_extent_m[1], 0.002], rgba=[0, 1, 0, 0.5],
                           contype=0, conaffinity=0)
    m = compile_root(root)
    d = mujoco.MjData(m)
    if open_joints:
        for link in model.links[1:]:
            if link.joint is not None:
                jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, added.joints[link.name])
                d.qpos[m.jnt_qposadr[jid]] = link.joint.open
    mujoco.mj_forward(m, d)
    cam = mujoco.MjvCamera()
    ext = max(model.size_m)
    cam.lookat[:] = [0, 0, model.size_m[2] / 2]
    cam.distance = 2.2 * ext + 0.1
    cam.azimuth, cam.elevation = 120.0, -25.0
    with mujoco.Renderer(m, size, size) as r:
        r.update_scene(d, cam)
        return r.render()


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("categories", nargs="*", help="categories to render (default: all with a builder)")
    ap.add_argument("--out", default="preview")
    ap.add_argument("--open", action="store_true", help="show openables open")
    args = ap.parse_args(argv)
    from .assets import has_builder

    names = args.categories or [c for c in CATEGORIES if has_builder(c)]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for n in names:
        Image.fromarray(render_asset(n, open_joints=args.open)).save(out / f"{n}.png")
        print(out / f"{n}.png")


if __name__ == "__main__":
    main()
