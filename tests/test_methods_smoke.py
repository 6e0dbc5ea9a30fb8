"""Every registered memory method runs a smoke episode end to end, and the same seed gives the same row."""

from __future__ import annotations

import pytest

from hitmem_cli.agent import ExplorationCache
from hitmem_cli.bench.methods import MEMORY_METHODS, method_episode
from hitmem_cli.bench.runner import load_tasks
from hitmem_cli.sim.env import DynaEnv


@pytest.fixture(scope="module")
def living_room():
    task = load_tasks("smoke_living_room")[0]
    with DynaEnv(task.scene, render_rgb=False) as env:
        yield env, task


@pytest.mark.parametrize("name", sorted(MEMORY_METHODS))
def test_method_runs_a_smoke_episode_deterministically(name, living_room):
    env, task = living_room
    fn = method_episode(name)
    cache = ExplorationCache()
    first = fn(env, task, seed=0, level="clear", planner="rule", cache=cache).to_json()
    assert first["method"] == name and not first["error"], first.get("error")
    assert 0 < first["exploration_steps"] <= first["steps"] <= 500
    info = first["method_info"]
    assert sum(info["steps_by_phase"].values()) == first["steps"]
    assert info["plan_exact"] and info["memory_nodes"] > 0
    assert all({"attempts", "found", "relocation_started", "relocation_found"} <= set(s) for s in info["searches"])
    again = fn(env, task, seed=0, level="clear", planner="rule", cache=cache).to_json()  # the cached exploration
    assert cache.hits == 1

    def same(r):
        return {k: v for k, v in r.items() if k not in ("wall_s", "timing")}

    assert same(again) == same(first)
    # the frames each rendered: every tick after the pre-exploration (the human's ticks render too), which the
    # second replayed from the cache without rendering (the first may have found it on disk)
    executed = again["steps"] - again["exploration_steps"]
    assert first["timing"]["frames"] >= again["timing"]["frames"] >= executed > 0
    assert again["timing"]["render_s"] > 0
