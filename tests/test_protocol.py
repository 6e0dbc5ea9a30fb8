"""The step budgets of an episode (``bench.protocol``): fixed for benchmark versions 1-3, scaled with the house's
floor from version 4 (the generated house set) on, and what the episode, the controller and the cache use."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from hitmem_cli.bench.protocol import EXPLORE_STEPS, STEP_LIMIT, Budgets, budgets, scene_budgets
from hitmem_cli.bench.spec import DYNA_HOUSES, DYNA_V2, load_task_file, task_files


def _scene(floor_m2: float):
    return SimpleNamespace(floor_m2=lambda: floor_m2)


@pytest.mark.parametrize("version", [1, 2, DYNA_V2])
def test_versions_before_the_house_set_keep_200_and_500_steps_whatever_the_floor(version):
    task = SimpleNamespace(benchmark_version=version)
    assert budgets(task, _scene(12.0)) == budgets(task, _scene(150.0)) == Budgets(EXPLORE_STEPS, STEP_LIMIT)


def test_the_house_set_scales_both_budgets_with_eta_over_the_floor():
    task = SimpleNamespace(benchmark_version=DYNA_HOUSES)
    assert budgets(task, _scene(15.0)) == Budgets(200, 500)  # a room-sized floor: eta = 1
    assert budgets(task, _scene(20.0)) == Budgets(200, 500)
    assert budgets(task, _scene(50.0)) == Budgets(500, 1250)  # eta = 2.5
    assert budgets(task, _scene(104.0)) == Budgets(1040, 2600)  # an 8-room house
    assert scene_budgets(_scene(30.0)) == Budgets(300, 750)


def test_an_episode_and_the_controller_take_the_tasks_budgets():
    from hitmem_cli.agent.controller import Controller, ControllerConfig
    from hitmem_cli.bench.episode import Episode
    from hitmem_cli.sim.env import DynaEnv

    task = load_task_file(task_files()["house_8r_0_v4_t2"])
    with DynaEnv(task.scene, render_rgb=False, frames=False) as env:
        want = scene_budgets(env.scene)
        assert 100 < env.scene.floor_m2() < 110 and want.max_steps > 2 * STEP_LIMIT
        assert Episode(env, task).max_steps == want.max_steps
        assert Episode(env, task, max_steps=40).max_steps == 40
        ctl = Controller(env, task, method=None, planner=None)
        assert (ctl.max_steps, ctl.explore_budget) == (want.max_steps, want.explore_steps)
        ctl = Controller(env, task, method=None, planner=None, max_steps=70,
                         config=ControllerConfig(explore_max_steps=30))
        assert (ctl.max_steps, ctl.explore_budget) == (70, 30)
