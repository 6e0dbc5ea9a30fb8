"""Dyna v2 (benchmark_version 3): the committed task set, and its properties as the committed probe run shows them.

`results/probes/v2/` is made by `hitmem tasks probe dyna --seeds 3 --out results/probes/v2` (results/README.md).
These tests tie it to the tasks (a digest of the task set it measured), recompute the targets from its seed-0
rows, and replay one task's probes to the committed rows, so neither the tasks nor the probes can drift from
the figures the README quotes.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest

from hitmem_cli.bench.probes import PROBES, summarize
from hitmem_cli.bench.runner import load_tasks, read_rows
from hitmem_cli.bench.runner import run as run_method
from hitmem_cli.bench.spec import DYNA_V2, resolve_tasks
from hitmem_cli.sim.scene import load_scene
from hitmem_cli.tasks_cmd import tasks_digest

PROBE_DIR = Path(__file__).resolve().parents[1] / "results" / "probes" / "v2"
# the targets the committed probe run does not meet (README, "The Dyna benchmark"): none since the body of 26d3ab4
# (the fresh oracle at 96.3); a change that misses one fails here
KNOWN_UNMET: set[str] = set()


@pytest.fixture(scope="module")
def v2():
    return load_tasks("dyna")


@pytest.fixture(scope="module")
def committed():
    return json.loads((PROBE_DIR / "probe.json").read_text())


def test_dyna_names_v2_and_v1_keeps_its_own_name(v2):
    rooms = [t for t in v2 if not t.scene.startswith("house_")]
    houses = [t for t in v2 if t.scene.startswith("house_")]
    assert len(rooms) == 60 and len(houses) >= 12
    assert {t.benchmark_version for t in v2} == {DYNA_V2}
    assert Counter(t.scene for t in rooms) == {s: 5 for s in {t.scene for t in rooms}}  # 12 scenes x 5
    v1 = load_tasks("dyna-v1")
    assert len(v1) == 60 and {t.benchmark_version for t in v1} == {1}
    assert not {t.id for t in v1} & {t.id for t in v2}
    assert resolve_tasks("dyna-v2") == resolve_tasks("dyna")


def test_the_committed_probe_run_measured_these_tasks(v2, committed):
    assert committed["tasks_sha256"] == tasks_digest(v2), \
        "the v2 tasks changed since results/probes/v2 was made: re-run the probe command in its README"
    assert committed["seeds"] == 3 and committed["noise"] == "default"
    unmet = {k for k, tg in committed["overall"]["targets"].items() if not tg["met"]}
    assert unmet == KNOWN_UNMET, committed["overall"]["targets"]


def test_dyna_v2_targets_on_seed_0(v2, committed):
    rows = {p: [r for r in read_rows(PROBE_DIR / p / "episodes.jsonl") if r["seed"] == 0] for p in PROBES}
    assert all(len(rs) == len(v2) for rs in rows.values())
    scenes = {s: load_scene(s) for s in sorted({t.scene for t in v2})}
    views = {t["task"]: t["views"] for t in committed["tasks"]}
    targets = summarize(v2, rows, scenes, views)["overall"]["targets"]
    unmet = {k: (tg["value"], tg["op"], tg["bound"]) for k, tg in targets.items() if not tg["met"]}
    assert set(unmet) == KNOWN_UNMET, unmet


@pytest.mark.parametrize("probe", ["stale-oracle", "fresh-oracle"])
def test_a_task_replays_to_the_committed_probe_rows(tmp_path, probe, v2):
    task = next(t for t in v2 if t.id == "kitchen_1_v3_t1")
    rows, _ = run_method(probe, [task], tmp_path / probe, seeds=1, workers=1, progress=lambda m: None,
                         options={"noise": "default"})
    want = next(r for r in read_rows(PROBE_DIR / probe / "episodes.jsonl")
                if r["task"] == task.id and r["seed"] == 0)
    keys = ("success", "goal_met", "steps", "exploration_steps", "failure")
    assert {k: rows[0][k] for k in keys} == {k: want[k] for k in keys}
