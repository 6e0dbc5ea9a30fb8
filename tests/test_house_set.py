"""The house set (benchmark_version 5, ``tasks/houses_v5/``, ``--tasks houses``) and its frozen first draft (version
4, ``tasks/houses/``, ``--tasks houses-v4``): their tasks, and their properties as the committed probe runs show them
(`hitmem tasks probe houses --seeds 1 --out results/probes/houses_v5`; v4: `results/probes/houses`)."""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

import pytest

from hitmem_cli.bench.draft import house_kinds
from hitmem_cli.bench.probes import PROBES, SCHEMA, summarize
from hitmem_cli.bench.runner import load_tasks, read_rows
from hitmem_cli.bench.spec import DYNA_HOUSES, HOUSES_V5
from hitmem_cli.sim.scene import load_scene
from hitmem_cli.tasks_cmd import tasks_digest

PROBES_DIR = Path(__file__).resolve().parents[1] / "results" / "probes"
# per version: the selector, the committed probe run, and what that run does not meet (README, "The house set").
# v4: the stale oracle solves 12 of 60 (target <= 15%; 10 of them a near_original move), and its kind plan uses
# neither other_carrier nor closed_receptacle. v5 plans every kind (draft.house_kinds) and keeps every move but a
# carried receptacle's out of sight: the schema is used, and the stale oracle still solves 11 of 60, all 7
# near_original moves among them (each into a closed container within 1 m, which the body opens at the old place).
# The fresh oracle's >= 95% needs the body's wall test (EgoMap.walls_between): without it, 80% on v4
SETS = {DYNA_HOUSES: ("houses-v4", PROBES_DIR / "houses", {"stale_sr", "schema_used"}),
        HOUSES_V5: ("houses", PROBES_DIR / "houses_v5", {"stale_sr"})}


@pytest.fixture(scope="module", params=sorted(SETS))
def house_set(request):
    selector, probe_dir, unmet = SETS[request.param]
    return request.param, load_tasks(selector), probe_dir, unmet


def test_twelve_tasks_per_room_count_half_of_them_across_rooms(house_set):
    version, houses, _, _ = house_set
    rooms = Counter(int(re.match(r"house_(\d+)r_\d+$", t.scene).group(1)) for t in houses)
    assert rooms == {2: 12, 3: 12, 4: 12, 6: 12, 8: 12}
    assert {t.benchmark_version for t in houses} == {version}
    assert sum(any(d.kind == "other_room" for d in t.external_agent) for t in houses) >= len(houses) / 2
    assert all(3 <= len(t.subgoals) <= 5 for t in houses)


def test_every_target_is_named_once_in_its_house(house_set):
    """Versions 4 and 5 name a picked object by a category unique in the house, or by the unique receptacle it
    starts on ("the knife from the mug"): no method grounds a room phrase."""
    scenes = {s: load_scene(s) for s in sorted({t.scene for t in house_set[1]})}
    for t in house_set[1]:
        scene = scenes[t.scene]
        cats = Counter(e.category for e in scene.catalog.entries.values())
        for sg in t.subgoals:
            if sg[0] == "Pick":
                oid = t.targets[sg[1]]
                parent = scene.parents.get(oid)
                assert cats[sg[1]] == 1 or (parent is not None and cats[scene.catalog[parent].category] == 1), \
                    (t.id, sg)


def test_version_5_plans_every_kind_across_the_houses():
    """v4 planned other_room, near_original and moved_receptacle in every house; v5 rotates all four of v2's kinds
    into tasks 2 and 4 over the 15 houses, each 7 or 8 times."""
    planned = Counter(k for r in (2, 3, 4, 6, 8) for s in range(3) for k in house_kinds(f"house_{r}r_{s}", 4, 5))
    assert planned["other_room"] == 30 and set(planned) == set(SCHEMA[:5])
    assert all(7 <= planned[k] <= 8 for k in SCHEMA[:4])
    assert house_kinds("house_2r_0", 4, 4) == ["other_room", "near_original", "other_room", "moved_receptacle"]
    assert house_kinds("my_flat", 4, 5) == house_kinds("my_flat", 4, 5)  # another name: by its CRC, the same


def test_the_committed_probe_run_measured_these_tasks(house_set):
    _, houses, probe_dir, known_unmet = house_set
    committed = json.loads((probe_dir / "probe.json").read_text())
    assert committed["tasks_sha256"] == tasks_digest(houses), \
        f"the house tasks changed since {probe_dir} was made: re-run the probe command above"
    unmet = {k for k, tg in committed["overall"]["targets"].items() if tg["met"] is False}
    assert unmet == known_unmet, committed["overall"]["targets"]
    rows = {p: read_rows(probe_dir / p / "episodes.jsonl") for p in PROBES}
    scenes = {s: load_scene(s) for s in sorted({t.scene for t in houses})}
    views = {t["task"]: t["views"] for t in committed["tasks"]}
    again = summarize(houses, rows, scenes, views)["overall"]
    assert {k: tg["met"] for k, tg in again["targets"].items()} == \
        {k: tg["met"] for k, tg in committed["overall"]["targets"].items()}
    assert again["other_room_moves"] >= 30 and 0 < again["other_room_moves_seen"] < again["other_room_moves"]
    if house_set[0] == HOUSES_V5:  # what the unmet stale target is made of: near_original, which the body's look
        # at the old place recovers without memory; every other kind within the target
        by_kind = again["stale_sr_by_kind"]
        assert by_kind["near_original"] == {"sr": 100.0, "tasks": 7}
        assert all(v["sr"] <= 15.0 for k, v in by_kind.items() if k != "near_original"), by_kind
