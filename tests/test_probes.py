"""The probe agents (bench.probes) and what the episode records about each displacement."""

from __future__ import annotations

import numpy as np
import pytest

from hitmem_cli.agent import ExplorationCache
from hitmem_cli.bench.episode import Episode
from hitmem_cli.bench.methods import method_episode
from hitmem_cli.bench.probes import OracleMemory, best_view_px, run_nothing, summarize, target_views
from hitmem_cli.bench.runner import load_tasks
from hitmem_cli.cli import main
from hitmem_cli.sim.actions import Action
from hitmem_cli.sim.env import DynaEnv
from hitmem_cli.sim.scene import load_scene


def _nothing(task_id: str) -> dict:
    task = load_tasks(task_id)[0]
    with DynaEnv(task.scene, render_rgb=False) as env:
        return run_nothing(env, task).to_json()


def test_nothing_succeeds_only_where_the_human_meets_the_goal():
    row = _nothing("smoke_living_room")
    assert not row["success"] and row["steps"] == 1 and row["failure"] == "did nothing"
    # v1's living_room_3_t5: the human's own placement meets the goal (the Dyna v2 issue found it by hand)
    assert _nothing("living_room_3_t5")["success"]


def test_bursts_record_where_the_object_went():
    near = _nothing("smoke_living_room")["bursts"][0]
    # v1's near_original stays on the same furniture: the record shows it
    assert near["source"] == near["dest"] == "coffeetable_1" and 0 < near["moved_m"] < 1.5
    assert not near["other_room"] and near["seen_from_source"]
    boxed = _nothing("bedroom_1_t4")["bursts"][0]  # into a box that the human closes: no look at the dresser sees it
    assert (boxed["source"], boxed["dest"], boxed["seen_from_source"]) == ("dresser_1", "box_1", False)
    assert boxed["moved_m"] > 1.5 and not boxed["put_seen"]


def test_stale_oracle_remembers_the_start_and_fresh_oracle_the_present():
    task = load_tasks("smoke_living_room")[0]
    with DynaEnv(task.scene, render_rgb=False) as env:
        env.reset()
        stale, fresh = OracleMemory(env, task, stale=True), OracleMemory(env, task, stale=False)
        for m in (stale, fresh):
            m.observe(None, "explore")
            m.observe(None, "execute")  # execution begins: the stale oracle's snapshot
        before = env.world.position("candle_1")
        for name, oid in task.external_agent[0].actions:
            assert env.step(Action(name, agent="human", object_id=oid))[4]["success"]
        after = env.world.position("candle_1")
        assert np.linalg.norm(after[:2] - before[:2]) > 0.1

        def first(m):
            return m.search("Candle").next()

        assert np.linalg.norm(first(stale).position[:2] - before[:2]) < 0.1
        assert np.linalg.norm(first(fresh).position[:2] - after[:2]) < 0.1
        s = fresh.search("Candle")
        kinds = [(c.kind, c.label) for c in iter(s.next, None)]
        assert kinds == [("object", "Candle"), ("carrier", "CoffeeTable")]  # then the furniture it is on
        put = fresh.search("SideTable", kind="carrier").next()
        assert (put.kind, put.label) == ("carrier", "SideTable")
        lo, hi = env.rules.object_aabb("sidetable_2")
        assert np.allclose(put.bbox_min, lo) and np.allclose(put.bbox_max, hi)  # the task's side table, not the other


@pytest.mark.parametrize("probe", ["stale-oracle", "fresh-oracle"])
def test_oracles_run_through_the_shared_body(probe):
    task = load_tasks("smoke_living_room")[0]
    with DynaEnv(task.scene, render_rgb=False) as env:
        row = method_episode(probe)(env, task, seed=0, cache=ExplorationCache()).to_json()
    assert row["method"] == probe and not row["error"], row["error"]
    info = row["method_info"]
    assert info["planner"] == "oracle" and info["plan_exact"] and row["exploration_steps"] > 0
    assert sum(info["steps_by_phase"].values()) == row["steps"]
    # the move stays on the coffee table, next to where it was: the stale oracle gets it for free (v1's flaw)
    assert row["success"]


def _row(task, probe, success, bursts=()):
    return {"task": task, "method": probe, "seed": 0, "success": success, "goal_met": int(success), "goal_total": 1,
            "failure": "" if success else "x", "exploration_steps": 40, "bursts": list(bursts)}


def test_summary_checks_the_targets():
    tasks = load_tasks("smoke_living_room,bedroom_1_t4")
    burst = {"kind": "near_original", "object": "candle_1", "trigger": "before_start", "ok": True,
             "source": "coffeetable_1", "dest": "coffeetable_1", "moved_m": 0.3, "other_room": False,
             "seen_from_source": True, "put_seen": False}
    boxed = {**burst, "kind": "closed_receptacle", "object": "keychain_1", "source": "dresser_1", "dest": "box_1",
             "moved_m": 2.9, "seen_from_source": False}
    rows = {"nothing": [_row(t.id, "nothing", False) for t in tasks],
            "stale-oracle": [_row("smoke_living_room", "stale-oracle", True, [burst]),
                             _row("bedroom_1_t4", "stale-oracle", False, [boxed])],
            "fresh-oracle": [_row(t.id, "fresh-oracle", True) for t in tasks]}
    rows["fresh-oracle"][1] = _row("bedroom_1_t4", "fresh-oracle", False)
    scenes = {t.scene: load_scene(t.scene) for t in tasks}
    s = summarize(tasks, rows, scenes, {"smoke_living_room": {"candle_1": 300}, "bedroom_1_t4": {"keychain_1": 13}})
    assert s["overall"]["fresh_failures"] == s["overall"]["fresh_failures_unperceivable"] == 1
    targets = {k: (v["value"], v["met"]) for k, v in s["overall"]["targets"].items()}
    assert targets["nothing_sr"] == (0.0, True)
    assert targets["stale_sr"] == (50.0, False) and targets["fresh_sr"] == (50.0, False)
    assert targets["unseen_from_source"] == (50.0, True) and targets["put_unseen"] == (100.0, True)
    assert targets["near_original_ok"] == (0.0, False)  # the same coffee table
    assert targets["subgoals_ok"] == (50.0, False)  # the smoke task has 2 sub-goals
    assert targets["explore_median"] == (40.0, True)
    (near,) = s["tasks"][1]["bursts"] if s["tasks"][1]["task"] == "smoke_living_room" else s["tasks"][0]["bursts"]
    assert near["same_furniture"]


@pytest.mark.parametrize("argv, field", [(["tasks", "probe", "no_such_task"], "no_such_task"),
                                         (["tasks", "probe", "smoke", "--noise", "loud"], "--noise")])
def test_probe_bad_input_is_one_line(capsys, tmp_path, argv, field):
    with pytest.raises(SystemExit) as e:
        main([*argv, "--out", str(tmp_path / "p")])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and field in err


def test_the_body_finds_what_the_fresh_oracle_points_at_in_a_cabinet():
    """v1's kitchen_1_t5, found by the fresh-oracle probe: the butter knife and the cup are on the lower shelf of a
    base cabinet. From right in front the cabinet's own shelf hides them, and the cabinet the ego itself left open
    was not looked into again ("already open" ended the look). Now: a look from a step back, and an open container
    is looked into like one the body opens: the knife is found and picked. (Since the step back reaches 1.2 m,
    for Dyna v2's probes, the cup is then seen from 1.07 m, out of reach, and each of the 4 poses in reach the body
    walks to, to put the knife into it, is one where the shelf hides it again: the episode fails "lost from view",
    a limit of the body noted in issue 19.)"""
    task = load_tasks("kitchen_1_t5")[0]
    with DynaEnv(task.scene, render_rgb=False) as env:
        row = method_episode("fresh-oracle")(env, task, seed=0, cache=ExplorationCache()).to_json()
    pick = row["method_info"]["searches"][0]
    assert pick["category"] == "ButterKnife" and pick["found"], pick


def test_target_views_tell_a_hidden_target_from_a_visible_one():
    task = load_tasks("bedroom_1_t4")[0]  # the key chain goes into a box deep on the desk: no pose shows it
    with DynaEnv(task.scene, render_rgb=False) as env:
        views = target_views(env, task)
        assert views["keychain_1"] < 25 <= views["cellphone_1"], views
        Episode(env, task)  # the human has put it in the box and closed it
        pose = env.world.agents["ego"].cell, env.world.agents["ego"].horizon
        assert best_view_px(env, "keychain_1") == views["keychain_1"]
        assert not env.world.is_open("box_1")  # opened to look, closed again; the ego back where it was
        assert (env.world.agents["ego"].cell, env.world.agents["ego"].horizon) == pose
