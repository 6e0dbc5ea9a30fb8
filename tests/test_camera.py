"""The one-pass depth + segmentation renderer against mujoco.Renderer, and back-projection geometry."""

from __future__ import annotations

import os
import subprocess
import sys

import mujoco
import numpy as np

from hitmem_cli.sim.camera import Renderer, intrinsics
from hitmem_cli.sim.scene import EGO_CAMERA


def test_depth_and_segmentation_match_mujoco_renderer(tiny_scene):
    m = tiny_scene.model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    with Renderer(m, camera=EGO_CAMERA, hidden_groups=(2, 3, 4, 5)) as r:
        view = r.render(d)
    with mujoco.Renderer(m, 400, 400) as ref:  # mujoco's default options also hide groups 3-5
        ref.update_scene(d, EGO_CAMERA)
        ref.enable_depth_rendering()
        depth = ref.render()
        ref.enable_segmentation_rendering()
        seg = ref.render()
    hit = view.depth > 0
    assert hit.mean() > 0.5
    np.testing.assert_allclose(view.depth[hit], depth[hit], atol=1e-3)
    assert (view.geom_ids == np.where(seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM), seg[..., 0], -1)).mean() > 0.999


def test_segmentation_decodes_ids_above_255():
    """house_4's scene update holds more than 255 geoms unculled, so its id colours use a second byte."""
    from hitmem_cli.sim.env import DynaEnv

    with DynaEnv("house_4", render_rgb=False) as env:
        env.reset()
        m, d = env.world.model, env.world.data
        r = Renderer(m, camera=EGO_CAMERA, cull=False)  # culled, fewer than 255 geoms would be in the scene
        view = r.render(d, rgb=False)
        r.close()
        assert r._scene.ngeom > 255
        with mujoco.Renderer(m, 400, 400) as ref:
            ref.update_scene(d, EGO_CAMERA, scene_option=r._opt)
            ref.enable_segmentation_rendering()
            seg = ref.render()
    expected = np.where(seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM), seg[..., 0], -1)
    assert (view.geom_ids == expected).mean() > 0.999  # fails when the second colour byte is ignored


def test_rgb_is_off_when_not_asked_for(tiny_scene):
    d = mujoco.MjData(tiny_scene.model)
    mujoco.mj_forward(tiny_scene.model, d)
    with Renderer(tiny_scene.model, camera=EGO_CAMERA) as r:
        v = r.render(d, rgb=False)
    assert v.rgb is None and v.depth is not None and v.geom_ids is not None


def test_a_seg_map_is_folded_into_the_segmentation(tiny_scene):
    m = tiny_scene.model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    seg_map = np.arange(m.ngeom + 1, dtype=np.int32) * 7 + 3
    seg_map[-1] = -5  # background (index -1)
    with Renderer(m, camera=EGO_CAMERA) as r:
        plain = r.render(d, rgb=False).geom_ids
        mapped = r.render(d, rgb=False, seg_map=seg_map).geom_ids
    assert len(np.unique(plain)) > 3
    np.testing.assert_array_equal(mapped, seg_map[plain])


def test_floor_pixels_back_project_to_height_zero(tiny_env):
    obs, *_ = tiny_env.step(__import__("hitmem_cli.sim.actions", fromlist=["Action"]).Action("LookDown"))
    floor = [tiny_env.scene.catalog.index[e.id] for e in tiny_env.scene.catalog.entries.values()
             if e.category == "Floor"]
    vs, us = np.nonzero(np.isin(obs.seg, floor))
    assert len(us) > 1000
    K = obs.intrinsics
    z = obs.depth[vs, us]
    cam_pts = np.stack([(us + 0.5 - K[0, 2]) * z / K[0, 0], -(vs + 0.5 - K[1, 2]) * z / K[1, 1], -z], axis=1)
    world = obs.cam_pos + cam_pts @ obs.cam_rot.T
    np.testing.assert_allclose(world[:, 2], 0.0, atol=0.01)
    assert abs(obs.cam_pos[2] - 1.5) < 1e-6


def test_intrinsics_for_a_90_degree_camera():
    K = intrinsics(400, 400, 90.0)
    assert np.isclose(K[0, 0], 200.0) and np.isclose(K[1, 1], 200.0) and K[0, 2] == 200 and K[1, 2] == 200


_DIGEST = """
import hashlib
from hitmem_cli.sim.env import DynaEnv
from hitmem_cli.sim.actions import Action
with DynaEnv("kitchen_1", render_rgb=False) as env:
    obs, _ = env.reset()
    h = hashlib.sha256(obs.depth.tobytes() + obs.seg.tobytes())
    for _ in range(3):
        obs, *_ = env.step(Action("RotateLeft"))
        h.update(obs.depth.tobytes() + obs.seg.tobytes())
print(h.hexdigest())
"""


def test_the_rasterizer_thread_count_does_not_change_pixels():
    """Workers rasterize in the calling thread (``worker_init``: LP_NUM_THREADS=0); frames must not depend on it."""
    digests = set()
    for threads in ("0", "2"):
        env = {**os.environ, "LP_NUM_THREADS": threads}
        out = subprocess.run([sys.executable, "-c", _DIGEST], capture_output=True, text=True, env=env, timeout=300)
        assert out.returncode == 0, out.stderr[-2000:]
        digests.add(out.stdout.strip())
    assert len(digests) == 1


def test_frustum_culling_changes_no_pixel_and_culls_in_a_house():
    """The culled render (default) equals the unculled one, depth, segmentation and RGB, at poses all around a room
    and an 8-room house (every heading, two tilts, standing in several rooms); in the house it leaves most geoms
    out of the scene update."""
    from hitmem_cli.sim.scene import load_scene
    from hitmem_cli.sim.world import World

    for name, stride in (("kitchen_1", 9), ("house_8r_0", 97)):
        scene = load_scene(name)
        world = World(scene)
        grid = scene.grid
        cells = sorted(grid.reachable(grid.cell_of(*scene.spec.ego_spawn[:2])))[::stride]
        culled, full = (Renderer(world.model, camera=EGO_CAMERA, cull=c) for c in (True, False))
        kept = []
        try:
            for k, cell in enumerate(cells):
                if cell == world.agents["human"].cell:
                    continue
                world.set_agent("ego", cell, 90 * (k % 4))
                world.set_horizon(30.0 * (k % 2))
                a = culled.render(world.data, seg_map=scene.catalog.geom_object)
                kept.append(culled._scene.ngeom)
                b = full.render(world.data, seg_map=scene.catalog.geom_object)
                assert np.array_equal(a.depth, b.depth) and np.array_equal(a.geom_ids, b.geom_ids), (name, cell)
                assert np.array_equal(a.rgb, b.rgb), (name, cell)
                assert culled._scene.ngeom <= full._scene.ngeom
            if name.startswith("house"):
                assert len(cells) >= 15 and np.median(kept) < 0.5 * full._scene.ngeom
        finally:
            culled.close()
            full.close()
