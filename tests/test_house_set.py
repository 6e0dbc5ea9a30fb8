"""The house set (benchmark_version 4, ``tasks/houses/``): its tasks, and their properties as the committed probe run
shows them (`results/probes/houses/`, made by `hitmem tasks probe houses --seeds 1 --out results/probes/houses`)."""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

import pytest

from hitmem_cli.bench.probes import PROBES, summarize
from hitmem_cli.bench.runner import load_tasks, read_rows
from hitmem_cli.bench.spec import DYNA_HOUSES
from hitmem_cli.sim.scene import load_scene
from hitmem_cli.tasks_cmd import tasks_digest

PROBE_DIR = Path(__file__).resolve().parents[1] / "results" / "probes" / "houses"
# what the committed probe run does not meet (README, "The house set"): the stale oracle solves 12 of 60 (target
# <= 15%; 10 of them a near_original move), and the house kind plan uses neither other_carrier nor
# closed_receptacle. The fresh oracle's 95% (target >= 95%) needs the body's wall test (EgoMap.walls_between):
# without it, 80%
KNOWN_UNMET = {"stale_sr", "schema_used"}


@pytest.fixture(scope="module")
def houses():
    return load_tasks("houses")


def test_twelve_tasks_per_room_count_half_of_them_across_rooms(houses):
    rooms = Counter(int(re.match(r"house_(\d+)r_\d+$", t.scene).group(1)) for t in houses)
    assert rooms == {2: 12, 3: 12, 4: 12, 6: 12, 8: 12}
    assert {t.benchmark_version for t in houses} == {DYNA_HOUSES}
    assert sum(any(d.kind == "other_room" for d in t.external_agent) for t in houses) >= len(houses) / 2
    assert all(3 <= len(t.subgoals) <= 5 for t in houses)


def test_every_target_is_named_once_in_its_house(houses):
    """Version 4 names a picked object by a category unique in the house, or by the unique receptacle it starts on
    ("the knife from the mug"): no method grounds a room phrase."""
    for t in houses:
        scene = load_scene(t.scene)
        cats = Counter(e.category for e in scene.catalog.entries.values())
        for sg in t.subgoals:
            if sg[0] == "Pick":
                oid = t.targets[sg[1]]
                parent = scene.parents.get(oid)
                assert cats[sg[1]] == 1 or (parent is not None and cats[scene.catalog[parent].category] == 1), \
                    (t.id, sg)


def test_the_committed_probe_run_measured_these_tasks(houses):
    committed = json.loads((PROBE_DIR / "probe.json").read_text())
    assert committed["tasks_sha256"] == tasks_digest(houses), \
        "the house tasks changed since results/probes/houses was made: re-run the probe command above"
    unmet = {k for k, tg in committed["overall"]["targets"].items() if tg["met"] is False}
    assert unmet == KNOWN_UNMET, committed["overall"]["targets"]
    rows = {p: read_rows(PROBE_DIR / p / "episodes.jsonl") for p in PROBES}
    scenes = {s: load_scene(s) for s in sorted({t.scene for t in houses})}
    views = {t["task"]: t["views"] for t in committed["tasks"]}
    again = summarize(houses, rows, scenes, views)["overall"]
    assert {k: tg["met"] for k, tg in again["targets"].items()} == \
        {k: tg["met"] for k, tg in committed["overall"]["targets"].items()}
    assert again["other_room_moves"] == 30 and 0 < again["other_room_moves_seen"] < 30  # some seen, some not
