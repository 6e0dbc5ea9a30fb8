"""Each action rule, with a passing and a failing case, on the tiny test room."""

from __future__ import annotations

import numpy as np
import pytest

from hitmem_cli.sim.actions import Action
from hitmem_cli.sim.navigation import plan


def _step(env, name, **kw):
    privileged = kw.pop("privileged", False)
    obs, _, _, _, info = env.step(Action(name, **kw), privileged=privileged)
    return obs, info


def _pixel_of(env, obs, obj_id):
    ys, xs = np.nonzero(obs.seg == env.scene.catalog.index[obj_id])
    assert len(xs), f"{obj_id} not in view"
    k = len(xs) // 2
    return int(xs[k]), int(ys[k])


def _go(env, obj_id, agent="ego"):
    obs, info = _step(env, "GoToObject", object_id=obj_id, agent=agent, privileged=True)
    assert info["success"], info["reason"]
    return obs


def test_pickup_by_pixel_succeeds_and_a_bowl_carries_its_apple(tiny_env):
    env, w = tiny_env, tiny_env.world
    obs = _go(env, "bowl_1")
    before = w.position("apple_1") - w.position("bowl_1")
    obs, info = _step(env, "PickupObject", pixel=_pixel_of(env, obs, "bowl_1"))
    assert info["success"] and w.held_by("ego") == "bowl_1" and obs.holding
    _step(env, "RotateLeft")
    assert np.allclose(w.position("apple_1") - w.position("bowl_1"), np.array([-before[1], before[0], before[2]]),
                       atol=0.01)  # the apple turned with the bowl


def test_pickup_fails_too_far_not_visible_not_pickupable_and_full_hand(tiny_env):
    env, w = tiny_env, tiny_env.world
    steps = env.log.ego_steps
    _, info = _step(env, "PickupObject", point=tuple(w.position("apple_1")))
    assert (info["success"], info["reason"]) == (False, "too far")
    assert env.log.ego_steps == steps + 1  # a failed action still costs a step
    obs = _go(env, "apple_1")
    _, info = _step(env, "PickupObject", point=tuple(w.position("table_1") + [0.3, 0, 0.76]))
    assert info["reason"] == "not pickupable"
    _step(env, "RotateLeft")
    _step(env, "RotateLeft")
    _, info = _step(env, "PickupObject", point=tuple(w.position("apple_1") + [0, 0, 0.04]))
    assert info["reason"] == "not visible"
    _step(env, "RotateRight")
    obs, _ = _step(env, "RotateRight")
    obs, info = _step(env, "PickupObject", pixel=_pixel_of(env, obs, "apple_1"))
    assert info["success"]
    _, info = _step(env, "PickupObject", point=tuple(w.position("bowl_1") + [0.06, 0, 0.01]))
    assert info["reason"] == "hand not empty"


def test_pickup_inside_a_closed_receptacle_fails_until_it_is_opened(tiny_env):
    env = tiny_env
    _go(env, "cup_1", agent="human")
    _, info = _step(env, "PickupObject", object_id="cup_1", agent="human")
    assert info["reason"] == "inside a closed receptacle"
    _, info = _step(env, "OpenObject", object_id="cabinet_1", agent="human")
    assert info["success"] and env.world.is_open("cabinet_1")
    _, info = _step(env, "PickupObject", object_id="cup_1", agent="human")
    assert info["success"] and env.world.held_by("human") == "cup_1"


def test_put_needs_a_held_object_an_open_compatible_receptacle(tiny_env):
    env, w = tiny_env, tiny_env.world
    _go(env, "cabinet_1")
    _, info = _step(env, "PutObject", point=tuple(w.position("cabinet_1") + [0, -0.25, 0.5]))
    assert info["reason"] == "hand empty"
    obs = _go(env, "bowl_1")
    _step(env, "PickupObject", pixel=_pixel_of(env, obs, "bowl_1"))
    obs = _go(env, "cabinet_1")
    cab = _pixel_of(env, obs, "cabinet_1")
    _, info = _step(env, "PutObject", pixel=cab)
    assert info["reason"] == "receptacle closed"
    obs, info = _step(env, "OpenObject", pixel=cab)
    assert info["success"]
    _, info = _step(env, "OpenObject", pixel=_pixel_of(env, obs, "cabinet_1"))
    assert info["reason"] == "already open"
    obs, info = _step(env, "PutObject", pixel=_pixel_of(env, obs, "cabinet_1"))
    assert info["success"], info["reason"]
    assert w.support_of("bowl_1")[0] == "cabinet_1"
    assert w.support_of("apple_1") == ("bowl_1", "basin")  # contents travelled along


def test_put_rejects_incompatible_receptacles_and_non_receptacles(tiny_env):
    env, w = tiny_env, tiny_env.world
    obs = _go(env, "apple_1")
    _step(env, "PickupObject", pixel=_pixel_of(env, obs, "apple_1"))
    _go(env, "cabinet_1", agent="human")
    _step(env, "OpenObject", object_id="cabinet_1", agent="human")
    _go(env, "cabinet_1")
    _, info = _step(env, "PutObject", object_id="cabinet_1", privileged=True)
    assert info["reason"] == "Apple does not go in Cabinet"
    _go(env, "tv_1")
    _, info = _step(env, "PutObject", object_id="tv_1", privileged=True)
    assert info["reason"] == "not a receptacle"
    _go(env, "table_1")
    _, info = _step(env, "PutObject", object_id="table_1", privileged=True)
    assert info["success"] and w.support_of("apple_1") == ("table_1", "top")


def test_open_close_rules(tiny_env):
    env = tiny_env
    _go(env, "table_1", agent="human")
    _, info = _step(env, "OpenObject", object_id="table_1", agent="human")
    assert info["reason"] == "not openable"
    _go(env, "cabinet_1", agent="human")
    _, info = _step(env, "CloseObject", object_id="cabinet_1", agent="human")
    assert info["reason"] == "already closed"


def test_move_ahead_is_blocked_by_walls_and_by_the_other_agent(tiny_env):
    env = tiny_env
    env.reset(options={"ego_pose": (0.5, 0.5, 270), "human_pose": (1.0, 0.5, 0)})
    _, info = _step(env, "MoveAhead")
    assert info["success"] and env.world.agents["ego"].cell == env.scene.grid.cell_of(0.5, 0.25)
    _, info = _step(env, "MoveAhead")
    assert info["reason"] == "blocked"
    _step(env, "RotateLeft")
    _step(env, "MoveAhead")
    _, info = _step(env, "MoveAhead")  # (0.75, 0.25) -> (1.0, 0.25) is free; then turn into the human
    _step(env, "RotateLeft")
    _, info = _step(env, "MoveAhead")
    assert info["reason"] == "blocked"


def test_look_up_and_down_respect_the_horizon_limits(tiny_env):
    env = tiny_env
    assert _step(env, "LookDown")[1]["success"] and _step(env, "LookDown")[1]["success"]
    assert _step(env, "LookDown")[1]["reason"] == "horizon limit"
    assert env.world.agents["ego"].horizon == 60.0
    for _ in range(3):
        _step(env, "LookUp")
    assert _step(env, "LookUp")[1]["reason"] == "horizon limit"


def test_goto_position_expands_into_the_a_star_steps_with_a_frame_each(tiny_env):
    env = tiny_env
    grid = env.scene.grid
    st = env.world.agents["ego"]
    goal = grid.cell_of(3.5, 2.5)
    expected = plan(grid, (*st.cell, st.heading), [goal], blocked={env.world.agents["human"].cell},
                    goal_headings={goal: 90})
    obs, info = _step(env, "GoToPosition", position=(3.5, 2.5), heading_deg=90)
    assert info["success"] and info["steps"] == len(expected) == len(info["frames"])
    assert obs.ego_pose[:3] == (3.5, 2.5, 90)
    assert [f.tick for f in info["frames"]] == list(range(1, len(expected) + 1))


@pytest.mark.parametrize("action", [Action("PickupObject", object_id="apple_1"), Action("GoToObject",
                                                                                         object_id="apple_1")])
def test_ego_cannot_name_objects_by_simulator_id(tiny_env, action):
    with pytest.raises(PermissionError):
        tiny_env.step(action)


def test_unknown_action_is_rejected():
    with pytest.raises(ValueError, match="unknown action"):
        Action("Teleport")
