"""Every scene compiles, renders, has a complete catalog, and its objects rest where the file says."""

from __future__ import annotations

import re

import mujoco
import numpy as np
import pytest

from hitmem_cli.sim.spec import scene_files
from hitmem_cli.vocabulary import CATEGORIES

SCENES = sorted(scene_files())
ROOMS = [s for s in SCENES if not s.startswith("house_")]


def test_benchmark_scene_set_is_complete():
    for cat in ("kitchen", "living_room", "bedroom", "bathroom"):  # bathroom_4-6: Dyna v2's larger bathrooms
        ks = (1, 2, 3, 4, 5, 6) if cat == "bathroom" else (1, 2, 3)
        assert [f"{cat}_{k}" for k in ks] == [s for s in ROOMS if s.rsplit("_", 1)[0] == cat]
    assert {"house_2", "house_3", "house_4"} <= set(SCENES)
    # the generated house set (issue 20): 3 houses of each room count, as hitmem scenes generate house writes them
    assert [s for s in SCENES if re.fullmatch(r"house_\d+r_\d+", s)] == sorted(
        f"house_{n}r_{k}" for n in (2, 3, 4, 6, 8) for k in range(3))


@pytest.fixture(scope="module", params=SCENES)
def scene(request):
    from hitmem_cli.sim.scene import load_scene

    return load_scene(request.param)


def test_scene_has_enough_carriers_and_objects(scene):
    carriers = scene.catalog.of_role("carrier")
    carried = scene.catalog.of_role("carried")
    if scene.spec.category == "house":  # house_N (hand-made), house_<N>r_<seed> (generated): N rooms and a corridor
        assert scene.spec.room_count == int(re.match(r"house_(\d+)", scene.name).group(1))
        assert len(scene.spec.doors) >= len(scene.spec.rooms) - 1
    else:
        assert len(carriers) >= 8 and len(carried) >= 12


def test_every_geom_is_in_the_catalog(scene):
    owners = scene.catalog.geom_object[: scene.model.ngeom]
    missing = [mujoco.mj_id2name(scene.model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in np.flatnonzero(owners < 0)]
    assert not missing
    for e in scene.catalog.entries.values():
        assert e.category in CATEGORIES and e.role in ("carrier", "carried", "structure", "agent")


def test_carried_objects_rest_on_their_declared_receptacle_after_settling(scene):
    from hitmem_cli.sim.world import World

    world = World(scene)
    wrong = {o: (world.support_of(o), p) for o, p in scene.parents.items()
             if world.support_of(o) != (p, scene.parent_surface[o])}
    assert not wrong
    for o in scene.parents:
        assert world._tilt_deg(o) < 20.0


def test_scene_renders_depth_and_segmentation(scene):
    from hitmem_cli.sim.env import DynaEnv

    with DynaEnv(scene, render_rgb=True) as env:
        obs, _ = env.reset()
        assert obs.rgb.shape == (400, 400, 3) and obs.rgb.std() > 5
        assert obs.depth.shape == (400, 400) and (obs.depth > 0).mean() > 0.9
        assert 0.05 < obs.depth[obs.depth > 0].min() and obs.depth.max() < 15
        assert len(np.unique(obs.seg)) >= 3


def test_export_round_trips_through_mjcf(scene, tmp_path):
    from hitmem_cli.scenes_cmd import export_scene

    path = export_scene(scene.spec.source, tmp_path / "scene.xml")
    model = mujoco.MjModel.from_xml_path(str(path))
    assert model.ngeom == scene.model.ngeom and model.nbody == scene.model.nbody
    assert model.nmesh == scene.model.nmesh and 0 < len(list((tmp_path / "scene_assets").glob("*.msh"))) <= model.nmesh


def _frame_record():
    import json
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    import frame_digests

    return frame_digests, json.loads((Path(__file__).parent / "data" / "frame_digests.json").read_text())


def test_composed_scenes_draw_the_frames_of_the_mjspec_build_path():
    """Issue 23: scenes composed with dm_control.mjcf draw the depth and segmentation the MjSpec build path drew
    (tests/data/frame_digests.json, recorded by it before the change) at 5 poses in the 12 Dyna rooms, the 3
    hand-made houses and the 8-room house, with the same body and geom counts. Pixels compare on the rasteriser,
    MuJoCo and CPU that drew them (frame_digests.renderer); elsewhere only the counts are compared."""
    from hitmem_cli.sim import scene as scene_module

    frame_digests, record = _frame_record()
    same_renderer = frame_digests.renderer() == record["renderer"]
    for name, want in record["scenes"].items():
        scene_module._MEMO.clear()
        got = frame_digests.scene_digest(name)  # composed
        assert frame_digests.scene_digest(name) == got, name  # the process's copy of that build draws the same
        if not same_renderer:
            got, want = {k: got[k] for k in ("nbody", "ngeom")}, {k: want[k] for k in ("nbody", "ngeom")}
        assert got == want, name


def test_composed_scenes_give_the_smoke_rows_of_the_mjspec_build_path(tmp_path):
    """Issue 23: every method's smoke_living_room row (seed 0; wall and timing left out) through the CLI, as
    tests/data/smoke_rows_mjspec.jsonl has them from `hitmem run --method all --tasks smoke --seeds 1` at the
    MjSpec build path (a run in its own process: one thread per native library, as every run has), on the
    rasteriser, MuJoCo and CPU that recorded them (other CPUs' vector units may round embeddings differently)."""
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path

    frame_digests, record = _frame_record()
    if frame_digests.renderer() != record["renderer"]:
        pytest.skip(f"rows were recorded on {record['renderer']}")
    env = {**os.environ, "HITMEM_CACHE_DIR": str(tmp_path / "cache")}
    out = subprocess.run([sys.executable, "-m", "hitmem_cli.cli", "run", "--method", "all", "--tasks",
                          "smoke_living_room", "--seeds", "1", "--workers", "1", "--out", str(tmp_path / "run")],
                         capture_output=True, text=True, env=env, timeout=900)
    assert out.returncode == 0, out.stderr[-2000:]
    got = []
    for path in sorted((tmp_path / "run").glob("*/episodes.jsonl")):
        for line in path.read_text().splitlines():
            row = json.loads(line)
            row.pop("wall_s"), row.pop("timing")
            got.append(row)
    recorded = Path(__file__).parent / "data" / "smoke_rows_mjspec.jsonl"
    want = [json.loads(x) for x in recorded.read_text().splitlines()]
    assert [r["method"] for r in got] == [r["method"] for r in want]
    for g, w in zip(got, want, strict=True):
        assert g == w, g["method"]


def test_a_scene_loaded_again_is_a_copy_of_its_first_build(monkeypatch):
    from hitmem_cli.sim import scene as scene_module

    builds = []
    real = scene_module.build_scene
    monkeypatch.setattr(scene_module, "build_scene", lambda spec, **kw: builds.append(spec.name) or real(spec, **kw))
    scene_module._MEMO.clear()
    first, again = scene_module.load_scene("bedroom_2"), scene_module.load_scene("bedroom_2")
    assert builds == ["bedroom_2"] and again is not first and again.catalog is not first.catalog
    assert again.model.ngeom == first.model.ngeom and again.catalog.ids == first.catalog.ids
    monkeypatch.setattr(scene_module, "MEMO_BYTES", 0)  # off: every load builds
    scene_module.load_scene("bedroom_2")
    assert scene_module.load_scene("bedroom_2", keep_mjcf=True).mjcf_model is not None
    assert builds == ["bedroom_2"] * 3
