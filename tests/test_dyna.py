"""The committed benchmark v1 (60 Dyna tasks over 12 scenes, now `--tasks dyna-v1`), smoke and house tasks; every
demonstration replays (Dyna v2's, the default `dyna`, included; its own properties in test_dyna_v2.py)."""

from __future__ import annotations

import json
import re
from collections import Counter

import pytest

from hitmem_cli.bench.spec import TASK_ROOT, load_task_file, task_files
from hitmem_cli.cli import main

DYNA = {tid: load_task_file(p) for tid, p in task_files(TASK_ROOT / "dyna").items()}
ALL = task_files(TASK_ROOT)


def test_sixty_tasks_five_per_room_scene():
    per_scene = Counter(t.scene for t in DYNA.values())
    assert len(DYNA) == 60 and len(per_scene) == 12 and set(per_scene.values()) == {5}
    assert Counter(t.category for t in DYNA.values()) == {c: 15 for c in
                                                          ("kitchen", "living_room", "bedroom", "bathroom")}


def test_every_task_has_three_wordings_two_to_four_subgoals_and_a_displacement():
    for t in DYNA.values():
        words = [t.instructions.clear, t.instructions.medium, t.instructions.vague]
        assert len(set(words)) == 3, t.id
        assert 2 <= len(t.subgoals) <= 4, t.id
        relevant = set(t.targets.values())
        assert t.external_agent and all(d.object in relevant or d.kind == "moved_receptacle"
                                        for d in t.external_agent), t.id
        assert t.expert_steps and t.benchmark_version == 1


def test_displacement_kinds_and_triggers_are_mixed():
    kinds = Counter(d.kind for t in DYNA.values() for d in t.external_agent)
    for k in ("other_carrier", "near_original", "closed_receptacle", "moved_receptacle"):
        assert kinds[k] >= 6, kinds
    triggers = Counter(d.trigger.describe().split(":")[0] for t in DYNA.values() for d in t.external_agent)
    assert triggers["before_start"] >= 20 and triggers["after_subgoal"] >= 10 and triggers["at_step"] >= 2


def test_smoke_and_house_tasks():
    smoke = {load_task_file(p).category for p in task_files(TASK_ROOT / "smoke").values()}
    assert smoke == {"kitchen", "living_room", "bedroom", "bathroom"}
    houses = [load_task_file(p) for p in task_files(TASK_ROOT / "houses_v1").values()]
    assert {t.scene for t in houses} == {"house_2", "house_3", "house_4"}
    assert all(any(d.kind == "other_room" for d in t.external_agent) for t in houses)


@pytest.fixture(scope="module")
def envs():
    cache: dict = {}
    yield cache
    for env in cache.values():
        env.close()


@pytest.mark.parametrize("task_id", sorted(ALL))
def test_expert_demonstration_reaches_the_goal_in_its_recorded_steps(task_id, envs):
    from hitmem_cli.tasks_cmd import check_task_file

    check_task_file(ALL[task_id], envs)  # raises with the file and field when it does not


def test_other_room_displacements_change_room(envs):
    from hitmem_cli.bench.episode import Episode
    from hitmem_cli.sim.env import DynaEnv

    for p in task_files(TASK_ROOT / "houses_v1").values():
        t = load_task_file(p)
        d = next(d for d in t.external_agent if d.kind == "other_room" and d.trigger.before_start)
        env = envs.get(t.scene) or envs.setdefault(t.scene, DynaEnv(t.scene, render_rgb=False))
        start_room = env.scene.catalog[d.object].room
        Episode(env, t)
        assert env.world.room_of(d.object) not in ("", start_room), t.id


def test_smoke_run_reports_full_marks(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        main(["run", "--method", "expert", "--tasks", "smoke", "--out", str(tmp_path)])
    assert e.value.code == 0
    rows = [json.loads(x) for x in (tmp_path / "episodes.jsonl").read_text().splitlines()]
    assert len(rows) == 4 and all(r["success"] and r["spl"] == 1.0 for r in rows)
    out = capsys.readouterr().out
    assert re.search(r"^expert +4 +100\.00 +100\.00 +100\.00 +100\.00$", out, re.M), out  # the narrow summary
    assert all(len(line) <= 100 for line in out.split("\n\n")[-1].splitlines()[:-1]), out  # 100 columns, the
    # last line (where the files are) aside
    assert "| expert | 100.00 | 100.00 | 100.00 |" in (tmp_path / "table.md").read_text()


def test_tasks_list_json_shows_the_benchmark(capsys):
    with pytest.raises(SystemExit) as e:
        main(["tasks", "list", "--json"])  # Dyna v2: 60 room tasks on 12 scenes, 12 house tasks on 3 houses
    rows = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert e.value.code == 0 and len(rows) == 72 and len({r["scene"] for r in rows}) == 15
    assert all(r["levels"] == ["clear", "medium", "vague"] and r["displacements"] for r in rows)


@pytest.mark.parametrize("task_id", ["house_8r_0_v4_t1", "kitchen_2_v3_t3"])
def test_a_blind_replay_is_the_replay_with_frames(task_id):
    """``DynaEnv(frames=False)``, which ``hitmem validate`` and the replay test above use, renders only the
    segmentation of the ego's object actions; the expert's run is the same as with every frame rendered."""
    from hitmem_cli.bench.expert import replay_expert
    from hitmem_cli.sim.env import DynaEnv

    task = load_task_file(ALL[task_id])
    runs = []
    for frames in (True, False):
        with DynaEnv(task.scene, render_rgb=False, frames=frames) as env:
            r = replay_expert(env, task)
            runs.append((r.success, r.steps, r.goal_met, [(b["object"], b["ok"], b["dest"]) for b in r.bursts],
                         sorted(env.world.position(o).round(4).tolist() for o in task.targets.values())))
            obs = env.last_observation
            assert (obs.depth > 0).any() == frames and (obs.seg >= 0).any() == frames
    assert runs[0] == runs[1] and runs[0][0]
