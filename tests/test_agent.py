"""The episode controller and HitMem end to end on smoke tasks; the runner's order, resume and options."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from hitmem_cli.agent import ExplorationCache, noise_config
from hitmem_cli.bench.methods import method_episode
from hitmem_cli.bench.runner import load_tasks, parse_sets, read_rows
from hitmem_cli.bench.runner import run as run_all
from hitmem_cli.errors import HitmemError
from hitmem_cli.sim.env import DynaEnv

PHASES = ("exploration", "navigation", "search", "manipulation")


@pytest.fixture(scope="module")
def smoke():
    return {t.id: t for t in load_tasks("smoke")}


@pytest.fixture(scope="module")
def kitchen_env():
    with DynaEnv("kitchen_1", render_rgb=False) as env:
        yield env


def _comparable(row: dict) -> dict:
    return {k: v for k, v in row.items() if k not in ("wall_s", "timing")}


def test_hitmem_smoke_episode_end_to_end(smoke, kitchen_env):
    hitmem = method_episode("hitmem")
    cache = ExplorationCache()
    row = hitmem(kitchen_env, smoke["smoke_kitchen"], seed=0, level="clear", planner="rule", cache=cache).to_json()
    info = row["method_info"]
    assert row["method"] == "hitmem" and not row["error"]
    assert row["steps"] <= 500
    assert row["exploration_steps"] > 0 and info["steps_by_phase"]["exploration"] == row["exploration_steps"]
    assert sum(info["steps_by_phase"][p] for p in PHASES) == row["steps"]  # every step belongs to a phase
    assert info["plan"] == ["<Pick, Pot>", "<Put, Pot, Shelf>"] and info["plan_exact"]
    assert info["memory_nodes"] > 10 and info["trajectory_len"] > 0  # the human was seen carrying the pot
    # the human moved the pot before the start: the memory's pot node is a ghost, the search relocates it
    pick = info["searches"][0]
    assert pick["category"] == "Pot" and pick["attempts"]
    assert row["success"], row["failure"]
    assert row["spl"] == pytest.approx(row["expert_steps"] / row["steps"], abs=1e-6)
    # the same episode again replays the cached exploration and gives the same row
    again = hitmem(kitchen_env, smoke["smoke_kitchen"], seed=0, level="clear", planner="rule", cache=cache).to_json()
    assert cache.hits == 1
    assert _comparable(again) == _comparable(row)


def test_oracle_planner_and_step_limit(smoke, kitchen_env):
    from hitmem_cli.agent import Controller
    from hitmem_cli.methods.hitmem import HitMem
    from hitmem_cli.perception import get_encoder
    from hitmem_cli.planning import make_planner

    task = smoke["smoke_kitchen"]
    # 70: the pre-exploration from this start pose takes 64, so the execution runs out of steps in its first walk,
    # which stops at the limit (a GoTo's walk is cut there, not finished past it)
    ctl = Controller(kitchen_env, task, HitMem(get_encoder()), make_planner("oracle"), max_steps=70, cache=None)
    row = ctl.run().to_json()
    assert row["exploration_steps"] < 70 and row["steps"] == 70 and not row["success"]
    assert row["failure"] == "step limit"
    assert row["method_info"]["plan_exact"]


def test_set_params_route_and_reject(smoke, kitchen_env):
    from hitmem_cli.methods.hitmem import HitMem, split_params
    from hitmem_cli.perception import get_encoder

    mem, ret, other = split_params({"lambda_base": 0.05, "alpha1": 2.0, "hierarchy": False, "flag": True},
                                   extra=("flag",))
    assert mem == {"lambda_base": 0.05} and ret == {"alpha1": 2.0, "hierarchy": False} and other == {"flag": True}
    with pytest.raises(HitmemError, match="unknown parameter 'lamda_base'"):
        HitMem(get_encoder(), {"lamda_base": 0.05})
    for bad, needle in (({"lambda_base": "abc"}, "'lambda_base' for hitmem must be a number, got 'abc'"),
                        ({"top_k": 2.5}, "'top_k' for hitmem must be an integer"),
                        ({"hierarchy": "no"}, "'hierarchy' for hitmem must be true or false"),
                        ({"icp_refine": 3}, "'icp_refine' for hitmem must be a string"),
                        ({"theta_sup": 2.0}, "theta_sup must be in \\[0, 1\\]")):
        with pytest.raises(HitmemError, match=needle):
            HitMem(get_encoder(), bad)
    assert split_params({"lambda_base": 0, "fov_deg": None})[0] == {"lambda_base": 0.0, "fov_deg": None}
    assert parse_sets(["theta_sem=0.3", "hierarchy=false", "name=x"]) == {"theta_sem": 0.3, "hierarchy": False,
                                                                          "name": "x"}
    with pytest.raises(HitmemError, match="key=value"):
        parse_sets(["theta_sem"])
    params = {"agent_dropout": 0.3, "lambda_base": 0.1}
    cfg = noise_config("default", params)
    assert cfg.agent_dropout == 0.3 and params == {"lambda_base": 0.1}
    with pytest.raises(HitmemError, match="--noise"):
        noise_config("loud", {})


def test_runner_resume_drops_torn_line_and_keeps_key_order(tmp_path, smoke):
    tasks = [smoke["smoke_bathroom"], smoke["smoke_kitchen"]]
    out = tmp_path / "run"
    rows, _ = run_all("expert", tasks, out, seeds=2, progress=lambda s: None)
    full = (out / "episodes.jsonl").read_text().splitlines()
    assert [(r["task"], r["seed"]) for r in rows] == [("smoke_bathroom", 0), ("smoke_bathroom", 1),
                                                      ("smoke_kitchen", 0), ("smoke_kitchen", 1)]
    # a killed run: two whole rows and half of the third
    (out / "episodes.jsonl").write_text("\n".join(full[:2]) + "\n" + full[2][: len(full[2]) // 2])
    said = []
    rows2, _ = run_all("expert", tasks, out, seeds=2, resume=True, progress=said.append)
    assert any("torn last line" in s for s in said) and any("2 of 4" in s for s in said)
    again = read_rows(out / "episodes.jsonl")
    assert [_comparable(r) for r in again] == [_comparable(json.loads(x)) for x in full]
    # resuming with another config is refused, naming the field; more seeds extend the run
    with pytest.raises(HitmemError, match="config.json: seeds"):
        run_all("expert", tasks, out, seeds=1, resume=True, progress=lambda s: None)
    with pytest.raises(HitmemError, match="config.json: levels"):
        run_all("expert", tasks, out, seeds=3, levels=("vague",), resume=True, progress=lambda s: None)
    said = []
    rows3, _ = run_all("expert", tasks, out, seeds=3, resume=True, progress=said.append)
    assert [(r["task"], r["seed"]) for r in rows3] == [(t, s) for t in ("smoke_bathroom", "smoke_kitchen")
                                                        for s in range(3)]
    assert any("4 of 6" in s for s in said)
    assert [_comparable(r) for r in rows3 if r["seed"] < 2] == [_comparable(json.loads(x)) for x in full]
    assert json.loads((out / "config.json").read_text())["seeds"] == 3
    with pytest.raises(HitmemError, match="exists"):
        run_all("expert", tasks, out, seeds=2, progress=lambda s: None)
    # more tasks extend the run too (a suite's room part first, its houses later); fewer are refused
    said = []
    rows4, _ = run_all("expert", [*tasks, smoke["smoke_bedroom"]], out, seeds=3, resume=True, progress=said.append)
    assert any("6 of 9" in s for s in said) and len(rows4) == 9
    assert [_comparable(r) for r in rows4 if r["task"] != "smoke_bedroom"] == [_comparable(r) for r in rows3]
    with pytest.raises(HitmemError, match="config.json: tasks"):
        run_all("expert", tasks[:1], out, seeds=3, resume=True, progress=lambda s: None)


def test_runner_two_workers_give_the_same_rows(tmp_path, smoke):
    tasks = [smoke["smoke_bathroom"], smoke["smoke_bedroom"]]
    one, _ = run_all("expert", tasks, tmp_path / "w1", progress=lambda s: None)
    two, _ = run_all("expert", tasks, tmp_path / "w2", workers=2, progress=lambda s: None)
    assert [_comparable(r) for r in one] == [_comparable(r) for r in two]
    assert (tmp_path / "w2" / "table.md").read_text() == (tmp_path / "w1" / "table.md").read_text()


def test_a_users_method_class_runs_by_path(smoke, kitchen_env, monkeypatch):
    from pathlib import Path

    monkeypatch.syspath_prepend(str(Path(__file__).parents[1] / "examples"))
    fn = method_episode("latest_sighting:LatestSighting")
    row = fn(kitchen_env, smoke["smoke_kitchen"], seed=0, level="clear", planner="oracle").to_json()
    assert row["method"] == "latest_sighting" and not row["error"] and row["method_info"]["labels"] > 5
    with pytest.raises(HitmemError, match="cannot load 'latest_sighting:Nope'"):
        method_episode("latest_sighting:Nope").method_class()


def test_a_plan_the_checker_rejects_ends_the_episode_as_a_plan_error(smoke, kitchen_env):
    from hitmem_cli.agent import Controller
    from hitmem_cli.methods.hitmem import HitMem
    from hitmem_cli.perception import get_encoder
    from hitmem_cli.planning.types import Plan, SubGoal

    class Confused:
        name = "confused"

        def plan(self, instruction, *, task=None):
            return Plan([SubGoal("Pick", "Pot"), SubGoal("Put", "Pot", "Toilet")], planner=self.name)

    row = Controller(kitchen_env, smoke["smoke_kitchen"], HitMem(get_encoder()), Confused()).run().to_json()
    assert row["failure"] == "plan error" and not row["success"]
    info = row["method_info"]
    assert "Toilet" in info["planner_error"] and info["planner"] == "confused" and not info["plan_exact"]
    # nothing was attempted after the pre-exploration but Done
    assert row["steps"] == row["exploration_steps"] + 1


def test_a_row_scores_the_plan_it_executed_after_the_checker_repaired_it(smoke, kitchen_env):
    """The row's plan_exact is the checked plan's, as `hitmem plan-accuracy` scores it: a Put without its Pick is
    repaired to the gold plan and is exact."""
    from hitmem_cli.agent import Controller
    from hitmem_cli.methods.hitmem import HitMem
    from hitmem_cli.perception import get_encoder
    from hitmem_cli.planning.types import Plan, SubGoal

    class Terse:
        name = "terse"

        def plan(self, instruction, *, task=None):
            return Plan([SubGoal("Put", "Pot", "Shelf")], planner=self.name)

    row = Controller(kitchen_env, smoke["smoke_kitchen"], HitMem(get_encoder()), Terse()).run().to_json()
    info = row["method_info"]
    assert info["plan"] == ["<Pick, Pot>", "<Put, Pot, Shelf>"] and info["repairs"]
    assert info["plan_exact"] and info["plan_subgoal_acc"] == 1.0


def test_an_empty_plan_is_a_plan_error_not_a_goal_not_reached(smoke, kitchen_env):
    from hitmem_cli.agent import Controller
    from hitmem_cli.methods.hitmem import HitMem
    from hitmem_cli.perception import get_encoder
    from hitmem_cli.planning.types import Plan

    class Blank:
        name = "blank"

        def plan(self, instruction, *, task=None):
            return Plan([], planner=self.name)

    row = Controller(kitchen_env, smoke["smoke_kitchen"], HitMem(get_encoder()), Blank()).run().to_json()
    assert (row["failure"], row["method_info"]["planner_error"]) == ("plan error", "empty plan")


def test_the_rule_planners_plan_error_names_the_phrase_it_could_not_resolve(smoke, kitchen_env):
    from hitmem_cli.agent import Controller
    from hitmem_cli.methods.hitmem import HitMem
    from hitmem_cli.perception import get_encoder
    from hitmem_cli.planning.rule import RulePlanner

    task = smoke["smoke_kitchen"]
    task = task.model_copy(update={"instructions": task.instructions.model_copy(
        update={"clear": "Bring me the flurbish."})})
    row = Controller(kitchen_env, task, HitMem(get_encoder()), RulePlanner(get_encoder())).run().to_json()
    assert row["failure"] == "plan error" and not row["success"]
    assert "could not resolve 'the flurbish' as object" in row["method_info"]["planner_error"]


def _stat(pid) -> list[str]:
    """Fields of /proc/PID/stat after the command name ([0] state, [1] parent pid); [] when it is gone."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return []


def _children(pid: int) -> list[int]:
    return [int(p.name) for p in Path("/proc").iterdir() if p.name.isdigit() and _stat(p.name)[1:2] == [str(pid)]]


def _running(pid: int) -> bool:
    return _stat(pid)[:1] not in ([], ["Z"])  # a zombie has ended


def test_a_killed_run_resumes_without_losing_or_repeating_episodes(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    exe = [sys.executable, "-m", "hitmem_cli.cli", "run", "--method", "expert", "--tasks", "smoke", "--seeds", "3"]
    out = tmp_path / "killed"
    proc = subprocess.Popen([*exe, "--out", str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    path = out / "episodes.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (path.exists() and path.read_text().count("\n") >= 2):
        time.sleep(0.05)
    children = _children(proc.pid)
    os.kill(proc.pid, signal.SIGKILL)  # mid-run, no chance to clean up
    proc.wait()
    while time.monotonic() < deadline and any(_running(c) for c in children):
        time.sleep(0.1)  # its pool workers and encoder service notice and end (exit_with_parent)
    assert children and not [c for c in children if _running(c)]
    kept = path.read_text().count("\n")
    assert 2 <= kept < 12
    # the rest and a clean run in one process each (the rows do not depend on the executor: test_executors)
    done = subprocess.run([*exe, "--out", str(out), "--resume", "--workers", "1"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert f"resuming: {kept} of 12" in done.stdout
    clean = tmp_path / "clean"
    subprocess.run([*exe, "--out", str(clean), "--workers", "1"], check=True, capture_output=True)
    resumed = [_comparable(r) for r in read_rows(path)]
    assert resumed == [_comparable(r) for r in read_rows(clean / "episodes.jsonl")]
    assert len({(r["task"], r["seed"]) for r in resumed}) == 12


class _Tracer:
    """Records the ego's actions (name, success) during execution."""

    def __init__(self):
        self.actions = []

    def __getattr__(self, name):  # every other hook: nothing to record
        return lambda *a, **k: None

    def on_step(self, action, info, phase):
        self.actions.append((action.name, bool(info["success"])))


def test_the_body_opens_what_opens_at_any_kind_of_place(tiny_scene, tmp_path):
    """One body for every method: the same place (the closed cabinet holding the cup) named as a carrier (as
    HitMem names furniture), as a remembered object or as a place to look from (as DynaMem names places) gets the
    same manipulation: the cabinet is opened and the cup is picked. Before, only carrier candidates were opened."""
    from hitmem_cli.agent import Controller
    from hitmem_cli.bench.spec import parse_task
    from hitmem_cli.methods.base import MemoryMethod, Search
    from hitmem_cli.methods.retrieval import Candidate
    from hitmem_cli.perception import NoiseConfig
    from hitmem_cli.planning import make_planner
    from hitmem_cli.sim.env import DynaEnv

    task = parse_task({"benchmark_version": 1, "id": "tiny_pick_cup", "scene": "tiny_room", "category": "kitchen",
                       "instructions": {"clear": "Pick up the cup.", "medium": "The cup, please.",
                                        "vague": "I need something to drink from."},
                       "subgoals": [["Pick", "Cup"]], "targets": {"Cup": "cup_1"},
                       "external_agent": [{"trigger": {"at_step": 450}, "kind": "near_original", "object": "bowl_1",
                                           "actions": [["GoToObject", "tv_1"]]}],  # after the task: never fires
                       "goal": [{"object": "cup_1", "held": True}],
                       "expert": [[["GoToObject", "cup_1"], ["PickupObject", "cup_1"]]], "expert_steps": 10},
                      "tiny_pick_cup")
    with DynaEnv(tiny_scene, render_rgb=False) as env:
        env.reset()
        # the test double reads ground truth to name the place (the controller under test does not)
        x, y, z = env.world.position("cabinet_1")
        lo, hi = np.array([x - 0.3, y - 0.25, 0.0]), np.array([x + 0.3, y + 0.25, max(0.4, 2 * z)])

        class OnePlace(MemoryMethod):
            name = "one_place"

            def __init__(self, kind, label, look_around=False):
                self.kind, self.label, self.look = kind, label, look_around

            def observe(self, percept, phase):
                pass

            def search(self, category, *, kind="object", source=None, near=None):
                cand = Candidate(kind=self.kind, node_id=1, label=self.label, position=(lo + hi) / 2,
                                 bbox_min=lo, bbox_max=hi, score=1.0, stage="semantic")

                class Once(Search):
                    left, attempts, look_around = [cand], [], self.look

                    def next(self):
                        return self.left.pop() if self.left else None

                    def report(self, c, found):
                        self.attempts.append(c.attempt(found))

                    def record(self):
                        return {"attempts": self.attempts, "found": any(a["found"] for a in self.attempts),
                                "relocation_started": False, "relocation_found": False}

                return Once()

            def stats(self):
                return {}

        manipulations = {}
        for kind, label in (("carrier", "Cabinet"), ("place", "Cup"), ("object", "Cup")):
            tracer = _Tracer()
            row = Controller(env, task, OnePlace(kind, label), make_planner("oracle"), cache=None, tracer=tracer,
                             noise=NoiseConfig.none(), max_steps=200).run()
            moves = {"MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown", "GoToPosition", "Done"}
            manipulations[kind] = [a for a in tracer.actions if a[0] not in moves]
            assert row.success, (kind, row.failure, tracer.actions)
        # a search that asks for a look-around (DynaMem's protocol) gets a turn in place before each query
        tracer = _Tracer()
        Controller(env, task, OnePlace("place", "Cup", look_around=True), make_planner("oracle"), cache=None,
                   tracer=tracer, noise=NoiseConfig.none(), max_steps=200).run()
        assert [a for a, _ in tracer.actions[:5]] == ["RotateLeft"] * 4 + ["GoToPosition"]
    assert manipulations["carrier"][0] == ("OpenObject", True)
    assert manipulations["place"] == manipulations["object"] == manipulations["carrier"], manipulations


def _det(label, lo, hi):
    from hitmem_cli.perception.types import Detection

    pts = np.array([lo, hi], float)
    return Detection(label, 1.0, np.zeros((2, 2), bool), (0, 0, 1, 1), pts, pts.mean(axis=0), np.zeros(4, np.float32),
                     500, 1.0, 0)


def test_the_body_acts_on_what_is_in_view_only_where_the_memory_agrees():
    """The in-view rule and the closed-container rule of the body (found by the fresh-oracle probe on Dyna v2):
    a toilet paper in view is taken at once only when the method's first place holds it (bathroom_4_v3_t5 took
    the one in front of it, not the one the task meant); a place to look from agrees with anything in view; a
    fridge door seen around the remembered egg counts as the place in view (to be opened), a shelf's does not."""
    from types import SimpleNamespace

    from hitmem_cli.agent.controller import Controller, ControllerConfig
    from hitmem_cli.methods.retrieval import Candidate

    body = Controller.__new__(Controller)  # the two rules read only the config and the current percept
    body.cfg = ControllerConfig()
    paper = _det("ToiletPaper", (1.0, 1.0, 0.4), (1.1, 1.1, 0.5))

    def cand(kind, x):
        lo, hi = np.array([x, 1.0, 0.4]), np.array([x + 0.1, 1.1, 0.5])
        return Candidate(kind, 1, "ToiletPaper", (lo + hi) / 2, lo, hi, 1.0, "semantic")

    assert body._holds(cand("object", 1.3), paper)  # within verify_radius_m (0.5 m) of the remembered box
    assert not body._holds(cand("object", 3.0), paper)  # the memory means another one: go there first
    assert body._holds(cand("place", 3.0), paper)
    egg = np.array([2.0, 2.5, 0.6])
    body.percept = SimpleNamespace(detections=[_det("Fridge", (1.6, 2.2, 0.0), (2.4, 2.7, 1.8))])
    assert body._closed_around(egg)
    body.percept = SimpleNamespace(detections=[_det("Shelf", (1.6, 2.2, 0.0), (2.4, 2.7, 1.8))])
    assert not body._closed_around(egg)
