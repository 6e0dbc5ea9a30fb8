"""The Gymnasium environment, hitmem report on fixed rows (golden table), and ablation suites."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from hitmem_cli.errors import HitmemError

DATA = Path(__file__).parent / "data"


def test_gym_env_passes_the_checker_and_finishes_a_task():
    from gymnasium.utils.env_checker import check_env

    from hitmem_cli.gym_env import VERBS, DynaGymEnv

    env = DynaGymEnv("smoke_kitchen", size=64)
    try:
        check_env(env, skip_render_check=True)
        obs, info = env.reset(options={"task": "smoke_kitchen"})
        assert obs["depth"].shape == (64, 64) and obs["semantic"].dtype.name == "int32"
        assert "pot" in info["instruction"] and info["goal_total"] == 1 and not info["success"]
        _, reward, terminated, truncated, info = env.step({"verb": VERBS.index("Done"), "pixel": [0, 0]})
        assert terminated and not truncated and reward == 0.0 and not info["success"]
        with pytest.raises(ValueError, match="options.task"):
            env.reset(options={"task": "nope"})
    finally:
        env.close()


def test_report_matches_the_golden_tables(tmp_path):
    from hitmem_cli.report import report

    runs = tmp_path / "runs"
    shutil.copytree(DATA / "report_runs", runs)
    files = report([runs], tmp_path / "out")
    names = sorted(p.name for p in files)
    assert {"table2.md", "table2.csv", "table2.tex", "table2_sr.png", "failures.md"} <= set(names)
    for name in ("table2.md", "table2.csv", "failures.md"):
        assert (tmp_path / "out" / name).read_text() == (DATA / "report_golden" / name).read_text(), name
    # re-running gives identical files, figures included
    before = {p.name: p.read_bytes() for p in files}
    again = report([runs], tmp_path / "out")
    assert {p.name: p.read_bytes() for p in again} == before


def test_rooms_table_reads_sr_per_room_count_with_task_intervals():
    from hitmem_cli.report import rooms_table

    def row(method, task, rooms, ok, seed=0, level="clear"):
        return {"method": method, "task": task, "rooms": rooms, "success": ok, "seed": seed,
                "instruction_level": level}

    rows = [row("a", f"h2_{i}", 2, i < 3) for i in range(4)] + [row("a", f"h8_{i}", 8, i < 1) for i in range(4)]
    rows += [row("b", f"h2_{i}", 2, True) for i in range(4)] + [row("a", "h2_0", 2, False, level="vague")]
    t = rooms_table(rows)
    assert t.header == ["Method", "2 rooms SR", "8 rooms SR", "all SR"]
    assert [r[0] for r in t.rows] == ["b", "a"]  # the higher SR first; the vague row is left out
    assert t.rows[1][1].startswith("75.0 [") and t.rows[1][2].startswith("25.0 [") and t.rows[1][3].startswith("50.0")
    assert t.rows[0][1] == "100.0 [100, 100]" and t.rows[0][2] == "-"
    assert "2 rooms 4, 8 rooms 4" in t.notes[0]
    assert rooms_table([r for r in rows if r["rooms"] == 2]) is None  # one room count: no table


def test_report_bad_input(tmp_path):
    from hitmem_cli.report import report

    with pytest.raises(HitmemError, match="no episodes.jsonl"):
        report([tmp_path], tmp_path / "out")
    with pytest.raises(HitmemError, match="no such folder"):
        report([tmp_path / "missing"], tmp_path / "out")
    runs = tmp_path / "runs"
    shutil.copytree(DATA / "report_runs", runs)
    shutil.copytree(runs / "hitmem", runs / "hitmem_copy")
    with pytest.raises(HitmemError, match="is also in"):
        report([runs], tmp_path / "out")
    (runs / "hitmem_copy").rename(tmp_path / "elsewhere")
    with pytest.raises(HitmemError, match="--format"):
        report([runs], tmp_path / "out", formats=("pdf",))


def test_a_variant_is_paired_with_its_own_reference():
    """``compare_to`` on a variant pairs it with that variant (the held-out vague wording with the task files' vague
    wording: the same task, seed and level), the others with the suite's reference."""
    from hitmem_cli.bench.suites import Suite
    from hitmem_cli.report import suite_pairs

    suite = Suite.model_validate({"name": "s", "variants": [
        {"name": "clear"}, {"name": "vague", "instructions": "vague"},
        {"name": "vague b", "instructions": "vague", "compare_to": "vague"}, {"name": "oracle", "planner": "oracle"}]})
    assert [suite.reference_of(v.name) for v in suite.variants] == ["clear", "clear", "vague", "clear"]

    def rows(level, wins):
        return [{"task": f"t{i}", "seed": 0, "instruction_level": level, "success": w, "spl": 0.5 * w,
                 "goal_met": int(w), "goal_total": 1} for i, w in enumerate(wins)]

    got = suite_pairs(suite, {"clear": rows("clear", [1, 1, 1, 0]), "vague": rows("vague", [1, 1, 0, 0]),
                              "vague b": rows("vague", [0, 0, 0, 0]), "oracle": rows("clear", [1, 1, 1, 1])})
    # the vague wording against the clear one: paired by task and seed (Table 6)
    assert [(p.a, p.b, p.keys, p.b_only) for p in got] == [("vague", "clear", 4, 1), ("vague b", "vague", 4, 2),
                                                         ("oracle", "clear", 4, 0)]
    with pytest.raises(ValueError, match=r"variants\[1\].compare_to: 'nope' is not a variant"):
        Suite.model_validate({"name": "s", "variants": [{"name": "a"}, {"name": "b", "compare_to": "nope"}]})


def test_suites_load_and_reject_bad_files(tmp_path):
    from hitmem_cli.bench.suites import load_suite, suite_names

    assert {"components", "tracking", "decay-scale", "descriptions"} <= set(suite_names())
    for name in suite_names():
        assert load_suite(name).variants
    with pytest.raises(HitmemError, match="Did you mean: components"):
        load_suite("component")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nvariants:\n  - {name: a, sett: {}}\n")
    with pytest.raises(HitmemError, match=r"bad.yaml: .*variants.*sett"):
        load_suite(str(bad))
    bad.write_text("name: x\nvariants:\n  - {name: A b}\n  - {name: a-b}\n")
    with pytest.raises(HitmemError, match="share the folder name 'a_b'"):
        load_suite(str(bad))


def test_ablate_runs_variants_and_report_builds_the_suite_table(tmp_path):
    from hitmem_cli.bench.suites import load_suite, run_suite
    from hitmem_cli.report import report

    suite_file = tmp_path / "mini.yaml"
    suite_file.write_text("name: mini\nmethod: hitmem\ntasks: smoke_bathroom\nvariants:\n"
                          "  - {name: full}\n  - {name: no decay, set: {lambda_base: 0.0}}\n")
    table = run_suite(load_suite(str(suite_file)), tmp_path / "abl", progress=lambda s: None)
    assert "| full |" in table and "| no decay |" in table
    rows = [json.loads(x) for x in (tmp_path / "abl" / "mini" / "no_decay" / "episodes.jsonl").read_text().splitlines()]
    assert len(rows) == 1 and rows[0]["method"] == "hitmem"
    cfg = json.loads((tmp_path / "abl" / "mini" / "no_decay" / "config.json").read_text())
    assert cfg["options"]["params"] == {"lambda_base": 0.0}
    files = report([tmp_path / "abl"], tmp_path / "rep")
    assert (tmp_path / "rep" / "mini.md").read_text().splitlines()[4].startswith("| full |")
    assert any(p.name == "mini.png" for p in files) and not any(p.name == "table2.md" for p in files)


def test_paired_statistics_separate_a_clear_difference_and_not_noise():
    from hitmem_cli.bench.paired import mcnemar_exact, paired, verdict

    assert mcnemar_exact(0, 0) == 1.0
    assert abs(mcnemar_exact(10, 0) - 2 * 0.5 ** 10) < 1e-12  # all ten discordant episodes one way
    assert abs(mcnemar_exact(3, 2) - 1.0) < 1e-12

    def rows(successes, seeds=3):
        return [{"task": f"t{i}", "seed": s, "instruction_level": "clear", "success": bool(ok), "spl": 0.5 * ok,
                 "goal_met": int(ok), "goal_total": 1} for i, ok in enumerate(successes) for s in range(seeds)]

    strong, weak = rows([1] * 30 + [0] * 10), rows([1] * 10 + [0] * 30)
    p = paired("A", strong, "B", weak)
    assert p.keys == 120 and p.tasks == 40 and (p.a_only, p.b_only) == (60, 0)
    assert p.diffs["SR"].value == 50.0 and p.diffs["SR"].low > 0 and p.sr_separable and verdict(p) == "A > B"
    assert paired("B", weak, "A", strong).diffs["SR"].high < 0
    # one task of forty flipped: within noise
    near = rows([1] * 29 + [0] * 11)
    q = paired("A", strong, "C", near)
    assert q.diffs["SR"].value == 2.5 and not q.sr_separable and verdict(q) == "not separable at this n"
    # only the shared keys count
    assert paired("A", strong, "D", strong[:3]).keys == 3 and paired("A", strong, "E", []) is None
    # the seed-to-seed flip rate beside it: a task whose seeds disagree
    noisy = [dict(r, success=r["success"] or (r["task"] == "t35" and r["seed"] == 1)) for r in weak]
    f = paired("A", strong, "F", noisy)
    assert f.a_flips == (0, 40) and f.b_flips == (1, 40)
    assert paired("A", strong, "D", strong[:3]).a_flips == (0, 1)  # one task, its three seeds
    # one wording against another (Table 6): the same task and seed at different levels
    vague = [dict(r, instruction_level="vague") for r in weak]
    v = paired("clear", strong, "vague", vague)
    assert v is not None and v.keys == 120 and v.diffs["SR"].value == 50.0 and verdict(v) == "clear > vague"
    assert paired("A", strong + vague, "B", [dict(r, instruction_level="medium") for r in weak]) is None


def test_report_writes_paired_tables_for_methods_and_suites(tmp_path):
    from hitmem_cli.report import report

    files = report([DATA / "report_runs"], tmp_path)
    text = (tmp_path / "table2_paired.md").read_text()
    assert "| hitmem vs dynamem | 16 |" in text and "McNemar" in text
    assert any(p.name == "table2_paired.tex" for p in files)


def test_suite_pairs_compare_with_the_reference_overall_and_per_group():
    from hitmem_cli.bench.suites import Suite
    from hitmem_cli.report import suite_pairs

    suite = Suite(name="s", group_by="rooms", compare_to="adaptive",
                  variants=[{"name": "fixed"}, {"name": "adaptive"}, {"name": "off"}])

    def rows(ok_by_rooms):
        return [{"task": f"r{n}_t{i}", "seed": 0, "instruction_level": "clear", "rooms": n, "success": bool(ok),
                 "spl": 0.0, "goal_met": int(ok), "goal_total": 1}
                for n, oks in ok_by_rooms.items() for i, ok in enumerate(oks)]

    pairs = suite_pairs(suite, {"fixed": rows({1: [1, 1], 8: [0, 0]}), "adaptive": rows({1: [1, 1], 8: [1, 1]}),
                                "off": []})
    names = [(p.a, p.b) for p in pairs]
    assert names == [("fixed", "adaptive"), ("fixed [rooms 1]", "adaptive [rooms 1]"),
                     ("fixed [rooms 8]", "adaptive [rooms 8]")]  # a variant without rows is left out
    assert [p.diffs["SR"].value for p in pairs] == [-50.0, 0.0, -100.0] and pairs[2].keys == 2
    with pytest.raises(ValueError, match="compare_to: 'nope'"):
        Suite(name="s", compare_to="nope", variants=[{"name": "a"}])


def test_task_interval_resamples_tasks_with_their_seeds():
    from hitmem_cli.bench.metrics import task_interval

    def rows(oks, seeds=3):
        return [{"task": f"t{i}", "seed": s, "success": bool(ok)} for i, ok in enumerate(oks) for s in range(seeds)]

    sr, lo, hi = task_interval(rows([1] * 6 + [0] * 6))
    assert sr == 50.0 and lo < 35 and hi > 65  # 12 tasks: wide, whatever the 3 seeds
    assert task_interval(rows([1] * 12)) == (100.0, 100.0, 100.0) and task_interval([]) == (0.0, 0.0, 0.0)
    assert task_interval(rows([1] * 6 + [0] * 6, seeds=1))[1:] == (lo, hi)  # the same tasks: the same interval
