"""World state: openables with several doors or drawers, contents riding along, settling and ground truth."""

from __future__ import annotations

import numpy as np
import pytest

from hitmem_cli.sim.scene import build_scene
from hitmem_cli.sim.spec import parse_scene
from hitmem_cli.sim.world import World

SPEC = {
    "name": "storage", "category": "kitchen",
    "rooms": [{"name": "k", "type": "kitchen", "min": [0, 0], "max": [4, 3]}],
    "furniture": [{"id": "drawer_1", "category": "Drawer", "pos": [1.0, 2.7]},
                  {"id": "fridge_1", "category": "Fridge", "pos": [3.0, 2.55]}],
    "objects": [{"id": "fork_1", "category": "Fork", "in": "drawer_1"},
                {"id": "apple_1", "category": "Apple", "in": "fridge_1"}],
    "ego_spawn": [1.0, 1.0, 90], "human_spawn": [3.0, 1.0, 90],
}


@pytest.fixture(scope="module")
def world():
    return World(build_scene(parse_scene(SPEC, "storage.yaml")))


def test_drawer_contents_slide_out_with_the_drawer(world):
    world.reset()
    before = world.position("fork_1")
    world.set_open("drawer_1", True)
    moved = world.position("fork_1") - before
    assert moved[1] < -0.1 and abs(moved[0]) < 1e-6 and abs(moved[2]) < 1e-6  # out of the front (-y)
    assert world.support_of("fork_1") == ("drawer_1", world.parent_surface["fork_1"])
    world.set_open("drawer_1", False)
    np.testing.assert_allclose(world.position("fork_1"), before, atol=1e-9)


def test_every_door_of_an_openable_opens_together(world):
    world.reset()
    joints = world._joints["fridge_1"]
    assert len(joints) >= 2
    world.set_open("fridge_1", True)
    assert world.is_open("fridge_1")
    assert all(abs(world.data.qpos[adr] - v) < 1e-9 for adr, _, v, _ in joints)
    assert world.enclosing_closed("apple_1") is None
    world.set_open("fridge_1", False)
    assert world.enclosing_closed("apple_1") == "fridge_1"


def test_reset_restores_the_initial_state(world):
    world.set_open("fridge_1", True)
    world.pick("ego", "fork_1")
    world.reset()
    assert not world.is_open("fridge_1") and world.held_by("ego") is None
    assert world.support_of("fork_1")[0] == "drawer_1"


def _counter_scene(**extra):
    spec = {
        "name": "counter", "category": "kitchen",
        "rooms": [{"name": "k", "type": "kitchen", "min": [0, 0], "max": [4, 3]}],
        "furniture": [{"id": "counter_1", "category": "CounterTop", "pos": [2.0, 2.6], "size_m": [1.2, 0.65, 0.92]},
                      {"id": "micro_1", "category": "Microwave", "pos": [1.75, 2.6], "on": "counter_1"},
                      {"id": "art_1", "category": "Painting", "pos": [2.0, 2.93]}],
        "objects": [{"id": f"apple_{k}", "category": "Apple", "on": "counter_1"} for k in range(4)],
        "ego_spawn": [1.0, 1.0, 90], "human_spawn": [3.0, 1.0, 90],
    }
    for key, fn in extra.items():
        fn(spec[key])
    return build_scene(parse_scene(spec, "counter.yaml"))


def test_objects_are_not_placed_into_an_appliance_standing_on_the_counter():
    scene = _counter_scene()
    world = World(scene)
    (micro,) = scene.fixtures[("counter_1", "top")]
    for k in range(4):
        p = world.position(f"apple_{k}")
        assert world.support_of(f"apple_{k}") == ("counter_1", "top")
        assert not (micro.xmin - 0.04 < p[0] < micro.xmax + 0.04 and micro.ymin - 0.04 < p[1] < micro.ymax + 0.04)


def test_a_painting_may_hang_above_furniture_but_an_appliance_must_fit_its_counter():
    from hitmem_cli.sim.spec import SceneError

    _counter_scene()  # the painting at y=2.93 overlaps the counter's footprint: allowed, it hangs on the wall
    with pytest.raises(SceneError, match=r"furniture\[1\] \(micro_1\).pos: .* does not fit on the top"):
        _counter_scene(furniture=lambda f: f[1].update(pos=[2.9, 2.6]))
