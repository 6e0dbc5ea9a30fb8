"""``hitmem reproduce``: which runs share episodes, the part folders it writes, a kill and a resume to the same rows,
and the claims' verdicts."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from hitmem_cli.bench.claims import MARGIN, Claim, claims_markdown, judge
from hitmem_cli.bench.reproduce import PARTS, parse_only, plan, plan_lines, shared_runs
from hitmem_cli.bench.runner import read_rows
from hitmem_cli.errors import HitmemError
from hitmem_cli.methods.hitmem import HitMem

EXE = [sys.executable, "-m", "hitmem_cli.cli", "reproduce", "--only", "table2,components", "--tasks", "smoke",
       "--seeds", "1", "--workers", "1"]


def _comparable(row: dict) -> dict:
    return {k: v for k, v in row.items() if k not in ("wall_s", "timing")}


def test_equal_configurations_share_one_folder_and_different_ones_do_not():
    jobs, _ = plan(("table2", "components", "tracking", "decay-scale"), tasks="smoke", progress=lambda s: None)
    folder_of = {j.folder: name for name, js in shared_runs(jobs).items() for j in js}
    hitmem = folder_of["table2/hitmem"]
    # Table 2's HitMem is Table 3's and Table 4's full, and Fig. 5's adaptive rate (lambda_base: 0.1 is HitMem's
    # default): one configuration
    assert folder_of["components/full"] == folder_of["tracking/full"] == hitmem
    assert folder_of["decay-scale/adaptive_0_1_eta"] == hitmem
    # a fixed 0.1 switches eta off; an agent never seen is a noise override; each is a configuration of its own
    assert folder_of["decay-scale/lambda_0_1"] != hitmem
    assert folder_of["tracking/affinity_only"] != hitmem
    assert folder_of["decay-scale/no_decay"] == folder_of["components/w_o_decay"]  # lambda_base 0 in both
    assert len(set(folder_of.values())) == len(folder_of) - 4
    assert len({folder_of[f"table2/{m}"] for m in ("hitmem", "dynamem", "dovsg", "conceptgraphs", "delta")}) == 5


def test_canonical_params_leave_out_what_changes_nothing():
    assert HitMem.canonical_params({"lambda_base": 0.1}) == {}
    assert HitMem.canonical_params({"lambda_base": 0.1, "scale_decay": False}) == {"scale_decay": False}
    assert HitMem.canonical_params({"lambda_base": 0}) == {"lambda_base": 0.0}
    with pytest.raises(HitmemError, match="unknown parameter 'flurb'"):
        HitMem.canonical_params({"flurb": 1})


def test_only_names_parts_and_an_unknown_part_is_one_line_exit_2(tmp_path):
    assert parse_only(None) == PARTS
    assert parse_only("components,table2") == ("table2", "components")  # the module's order
    with pytest.raises(HitmemError, match="--only: unknown part 'tabel2'.*table2"):
        parse_only("tabel2")
    done = subprocess.run([*EXE[:4], "--only", "tabel2", "--out", str(tmp_path / "r")], capture_output=True,
                          text=True)
    assert done.returncode == 2
    assert done.stderr.strip().count("\n") == 0 and "--only: unknown part 'tabel2'" in done.stderr
    assert not (tmp_path / "r").exists()


def _rows(root) -> dict[str, list[dict]]:
    """The part folders' rows (the store, .episodes/, aside), wall times left out."""
    return {str(p.parent.relative_to(root)): [_comparable(r) for r in read_rows(p)]
            for p in sorted(root.glob("*/*/episodes.jsonl")) if not p.parts[-3].startswith(".")}


@pytest.fixture(scope="module")
def killed_and_clean(tmp_path_factory):
    """The same reproduction twice: once killed mid-way and resumed, once straight through; one exploration
    cache for both (the rows do not depend on it: test_cache)."""
    tmp = tmp_path_factory.mktemp("reproduce")
    env = {**os.environ, "HITMEM_CACHE_DIR": str(tmp / "cache")}
    killed = tmp / "killed"
    proc = subprocess.Popen([*EXE, "--out", str(killed)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=env)
    store = killed / ".episodes"
    deadline = time.monotonic() + 300

    def started() -> int:  # configurations with rows
        return sum(p.read_text().count("\n") > 0 for p in store.glob("*/episodes.jsonl")) if store.exists() else 0

    while time.monotonic() < deadline and started() < 2 and proc.poll() is None:
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert 1 <= started() < 8, "the kill came after the reproduction ended"
    again = subprocess.run([*EXE, "--out", str(killed)], capture_output=True, text=True, env=env)
    assert again.returncode == 2 and "pass --resume" in again.stderr  # nothing is run over silently
    resumed = subprocess.run([*EXE, "--out", str(killed), "--resume"], capture_output=True, text=True, env=env)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    clean = tmp / "clean"
    subprocess.run([*EXE, "--out", str(clean)], check=True, capture_output=True, env=env)
    return killed, clean, resumed.stdout


def test_a_killed_reproduction_resumes_to_the_rows_of_one_run_straight_through(killed_and_clean):
    killed, clean, stdout = killed_and_clean
    assert "resuming:" in stdout
    assert _rows(killed) == _rows(clean)
    rows = _rows(killed)
    assert sorted(rows) == sorted([f"table2/{m}" for m in ("conceptgraphs", "delta", "dovsg", "dynamem", "hitmem")]
                                  + [f"components/{v}" for v in ("full", "w_o_decay", "w_o_hierarchical_structure",
                                                                 "w_o_retrieval_strategy_and_decay")])
    assert all(len(r) == 4 for r in rows.values())  # the 4 smoke tasks, 1 seed, each once
    assert rows["components/full"] == rows["table2/hitmem"]  # shared, run once: 8 configurations for 9 runs
    assert len(list((killed / ".episodes").iterdir())) == 8


def test_the_part_folders_read_as_hitmem_ablate_and_run_wrote_them(killed_and_clean):
    killed, _, _ = killed_and_clean
    suite = json.loads((killed / "components" / "suite.json").read_text())
    assert [v["folder"] for v in suite["variants"]][0] == "full"
    config = json.loads((killed / "components" / "full" / "config.json").read_text())
    assert config["rows_from"].startswith(".episodes/hitmem-clear-")
    store = json.loads((killed / config["rows_from"] / "config.json").read_text())
    assert config["commits"] == store["commits"] and len(store["commits"]) == 1  # killed and resumed by one code
    assert config["tasks"] == ["smoke_bathroom", "smoke_bedroom", "smoke_kitchen", "smoke_living_room"]
    report = killed / "report"
    assert {"claims.md", "table2.md", "components.md", "components_paired.md"} <= {p.name for p in report.iterdir()}
    table2 = (report / "table2.md").read_text()
    assert "hitmem" in table2 and "stale-oracle" not in table2  # the store's folders are not runs of Table 2
    claims = (report / "claims.md").read_text()
    assert "| table2 | hitmem > dynamem (Table 2 ordering) |" in claims
    assert f"Rows written by the code at {store['commits'][0]} (8 configurations)." in claims
    assert "| tracking | class affinity helps (Table 4) | full vs trajectory only | 51.67 vs 40.00 | not run |" \
        in claims


def test_the_report_so_far_leaves_out_the_runs_not_done(killed_and_clean, tmp_path):
    """``--report-only`` on a reproduction with a run unfinished: its claims say "not run", the others are judged,
    and nothing runs."""
    import shutil

    from hitmem_cli.bench.reproduce import report_so_far

    killed, _, _ = killed_and_clean
    part = tmp_path / "part"
    shutil.copytree(killed, part)
    shutil.rmtree(part / "report")
    rows = (part / "components" / "w_o_decay" / "episodes.jsonl").read_text().splitlines(keepends=True)
    (part / "components" / "w_o_decay" / "episodes.jsonl").write_text("".join(rows[:2]))  # 2 of its 4 episodes
    said: list[str] = []
    files = report_so_far(part, ("table2", "components"), tasks="smoke", seeds=1, progress=said.append)
    assert files[0].name == "claims.md"
    assert "components: 3 of 4 runs done" in said and "table2: 5 of 5 runs done" in said
    claims = files[0].read_text()
    assert "| decay helps (Table 3) | full vs w/o decay | 51.67 vs 43.33 | not run | **not run** |" in claims
    assert "| the hierarchy helps (Table 3) | full vs w/o hierarchical structure | 51.67 vs 46.67 | not run" \
        not in claims
    suite = json.loads((part / "components" / "suite.json").read_text())
    assert [v["folder"] for v in suite["variants"]] == ["full", "w_o_hierarchical_structure",
                                                        "w_o_retrieval_strategy_and_decay"]
    names = sorted(p.name for p in (part / ".episodes").iterdir())
    assert names == sorted(p.name for p in (killed / ".episodes").iterdir())  # nothing ran
    assert len((part / "components" / "w_o_decay" / "episodes.jsonl").read_text().splitlines()) == 2


def test_a_dry_run_counts_what_is_done_and_what_is_left(killed_and_clean):
    killed, _, _ = killed_and_clean
    jobs, _ = plan(("table2", "components"), tasks="smoke", progress=lambda s: None)
    assert plan_lines(killed, jobs, seeds=1)[-1] == ("9 runs asking for 36 episodes: 32 distinct in 8 "
                                                      "configurations, 32 of them done, 0 to run")
    lines = plan_lines(killed, jobs, seeds=2)  # a second seed: the first is kept
    assert lines[-1].endswith("64 distinct in 8 configurations, 32 of them done, 32 to run")
    assert any(line.endswith("for table2/hitmem, components/full") for line in lines)


def test_a_narrower_resume_keeps_the_rows_of_what_it_leaves_out(killed_and_clean):
    """``--only table2 --tasks smoke_kitchen`` over the reproduction: nothing runs, the configuration folders keep
    their four tasks, the part folders are rewritten with the one asked for."""
    _, clean, _ = killed_and_clean
    before = {p.parent.name: p.read_text() for p in (clean / ".episodes").glob("*/episodes.jsonl")}
    exe = [a if a != "smoke" else "smoke_kitchen" for a in EXE]
    exe[exe.index("table2,components")] = "table2"
    done = subprocess.run([*exe, "--out", str(clean), "--resume"], capture_output=True, text=True,
                          env={**os.environ, "HITMEM_CACHE_DIR": str(clean.parent / "cache")})
    assert done.returncode == 0, done.stderr[-2000:]
    assert "resuming: 4 of 4 episodes already done" in done.stdout and "starting" not in done.stdout
    assert {p.parent.name: p.read_text() for p in (clean / ".episodes").glob("*/episodes.jsonl")} == before
    assert [r["task"] for r in read_rows(clean / "table2" / "hitmem" / "episodes.jsonl")] == ["smoke_kitchen"]


def _row(task: str, seed: int, ok: bool, rooms: int = 1) -> dict:
    return {"task": task, "seed": seed, "instruction_level": "clear", "success": ok, "spl": 0.5 * ok,
            "goal_met": int(ok), "goal_total": 1, "rooms": rooms, "method": "m", "category": "kitchen"}


def _runs(a_ok: list[bool], b_ok: list[bool]) -> dict[str, list[dict]]:
    return {"A": [_row(f"t{i}", 0, ok) for i, ok in enumerate(a_ok)],
            "B": [_row(f"t{i}", 0, ok) for i, ok in enumerate(b_ok)]}


def test_a_claim_is_reproduced_refuted_or_not_separable_from_the_paired_statistics():
    greater = Claim("p", "A > B", "", "A", "B")
    assert judge(greater, _runs([True] * 30, [False] * 30))[1] == "reproduced"
    assert judge(greater, _runs([False] * 30, [True] * 30))[1] == "refuted"
    assert judge(greater, _runs([True, False] * 15, [False, True] * 15))[1] == "not separable at this n"
    assert judge(greater, {"A": _runs([True], [True])["A"]}) == ("not run", "not run")
    robust = Claim("p", "robust", "", "A", "B", "robust")
    assert judge(robust, _runs([True] * 40, [True] * 40))[1] == "reproduced"  # no loss: the interval is [0, 0]
    assert judge(robust, _runs([True] * 40, [False] * 40))[1] == "refuted"  # a 100-point loss
    few = _runs([True] * 3 + [False] * 17, [False] * 20)  # a 15-point loss whose interval straddles the margin
    ours, verdict = judge(robust, few)
    assert verdict == "not separable at this n" and MARGIN == 5.0, ours
    close = Claim("p", "differ little", "", "A", "B", "close")
    assert judge(close, _runs([True] * 40, [True] * 40))[1] == "reproduced"
    assert judge(close, _runs([False] * 40, [True] * 40))[1] == "refuted"  # a 100-point gain is no "little"
    assert judge(robust, _runs([False] * 40, [True] * 40))[1] == "reproduced"  # but it is no loss


def test_the_trend_claim_compares_one_room_with_the_most_rooms():
    trend = Claim("p", "falls", "", "A", "", "trend")
    falls = [_row(f"r{i}", 0, True) for i in range(20)] + [_row(f"h{i}", 0, False, rooms=8) for i in range(20)]
    ours, verdict = judge(trend, {"A": falls})
    assert verdict == "reproduced" and "1 room 100.0" in ours and "8 rooms 0.0" in ours
    assert judge(trend, {"A": falls[:20]})[1] == "not run"


def test_claims_of_parts_not_run_say_so(tmp_path):
    text = claims_markdown(tmp_path)
    assert text.count("**not run**") == text.count("\n| ") - 1  # every claim row (the header row aside)
    assert "Verdicts: not run" in text


def test_a_run_records_the_commits_that_wrote_its_rows(monkeypatch):
    from hitmem_cli.bench import runner

    monkeypatch.setattr(runner, "source_commit", lambda: "bbb")
    assert runner._commits(None, todo=True) == ["bbb"]  # a new run
    assert runner._commits(["aaa"], todo=True) == ["aaa", "bbb"]  # resumed by other code: both on record
    assert runner._commits(["aaa", "bbb"], todo=True) == ["aaa", "bbb"]
    assert runner._commits(["aaa"], todo=False) == ["aaa"]  # nothing ran: nothing written by this code
    assert runner._commits("garbage", todo=True) == ["unknown", "bbb"]  # made before runs recorded it
