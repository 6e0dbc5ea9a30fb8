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
