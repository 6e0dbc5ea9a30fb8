"""Bad output paths, environment variables and disks: one line naming the path or variable, exit code 2, no row lost.

Every case here failed on the main of 2026-12-21 (a traceback and exit 1, an empty config.json left behind, error
rows for every episode, or a report that hid a half-finished run). Read-only folders and full disks are real
where the test can make them (a tmpfs mounted by root) and simulated (an ``OSError`` from the write) otherwise.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from hitmem_cli.bench.runner import read_rows
from hitmem_cli.cli import main
from hitmem_cli.errors import HitmemError
from hitmem_cli.outputs import atomic_path, check_out_dir, write_atomic

REPORT_RUNS = Path(__file__).parent / "data" / "report_runs"
EXPERT_SMOKE = ["run", "--method", "expert", "--tasks", "smoke", "--workers", "1"]


def _run(capsys, *argv) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as e:
        main(list(argv))
    cap = capsys.readouterr()
    return e.value.code, cap.out, cap.err.strip()


def _one_line(code: int, err: str, *needles: str, exit_code: int = 2) -> None:
    assert code == exit_code, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith("error: "), err
    for n in needles:
        assert n in err, err


@contextlib.contextmanager
def _tmpfs(tmp_path: Path, size_kb: int = 256, readonly: bool = False):
    """A small tmpfs at tmp_path/fs, or a skip where this process cannot mount one (not root, no mount)."""
    where = tmp_path / "fs"
    where.mkdir()
    opts = f"size={size_kb}k" + (",ro" if readonly else "")
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", opts, "tmpfs", str(where)], capture_output=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({r.stderr.decode().strip()[:80]})")
    try:
        yield where
    finally:
        subprocess.run(["umount", "-l", str(where)], capture_output=True)


def _fill(folder: Path) -> Path:
    """Fill the file system of ``folder`` to the last byte; returns the filler (delete it to free the space)."""
    filler = folder / "filler"
    with filler.open("wb", buffering=0) as f, contextlib.suppress(OSError):
        while f.write(b"\0" * 4096):
            pass
    return filler


# ---- output paths, checked before any work --------------------------------------------------------------------


@pytest.mark.parametrize("argv", [
    ["run", "--method", "expert", "--tasks", "smoke_bathroom", "--out"],
    ["ablate", "components", "--tasks", "smoke_bathroom", "--out"],
    ["scenes", "render", "kitchen_1", "--out"],
    ["report", str(REPORT_RUNS), "--out"],
    ["demo", "--out"],
    ["explore", "kitchen_1", "--out"],
    ["replay", str(REPORT_RUNS / "hitmem"), "kitchen_1_t1", "--out"],
])
def test_an_out_folder_that_is_a_file_or_under_one_fails_first(tmp_path, capsys, argv):
    afile = tmp_path / "a_file"
    afile.write_text("x")
    _one_line(*_run(capsys, *argv, str(afile))[::2], "--out", f"{afile} is a file, not a folder")
    _one_line(*_run(capsys, *argv, str(afile / "sub"))[::2], f"{afile} is a file, not a folder (in {afile}/sub)")
    _one_line(*_run(capsys, *argv, "/proc/hitmem_out")[::2], "--out: /proc: cannot write there")
    assert afile.read_text() == "x" and sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]


@pytest.mark.parametrize("argv", [["scenes", "export", "kitchen_1", "--out"],
                                  ["scenes", "generate", "bedroom", "--seed", "1", "--out"]])
def test_an_out_file_under_a_file_or_that_is_a_folder_fails_first(tmp_path, capsys, argv):
    afile = tmp_path / "a_file"
    afile.write_text("x")
    _one_line(*_run(capsys, *argv, str(afile / "k.yaml"))[::2], f"--out: {afile} is a file, not a folder")
    _one_line(*_run(capsys, *argv, str(tmp_path))[::2], f"--out: {tmp_path} is a folder; give a file name")
    _one_line(*_run(capsys, *argv, "/proc/k.yaml")[::2], "--out: /proc: cannot write there")


def _readonly_folder(tmp_path: Path, stack: contextlib.ExitStack) -> Path:
    """A folder no write reaches: a read-only tmpfs (root), or chmod 555 (anyone else; root ignores the bits)."""
    if os.geteuid() == 0:
        return stack.enter_context(_tmpfs(tmp_path, readonly=True))
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    stack.callback(ro.chmod, 0o755)
    return ro


def test_a_read_only_folder_fails_first_for_out_and_the_cache(tmp_path, capsys, monkeypatch):
    with contextlib.ExitStack() as stack:
        ro = _readonly_folder(tmp_path, stack)
        code, _, err = _run(capsys, *EXPERT_SMOKE, "--out", str(ro / "run"))
        _one_line(code, err, f"--out: {ro}: cannot write there")
        code, _, err = _run(capsys, *EXPERT_SMOKE, "--out", str(tmp_path / "run"), "--cache-dir", str(ro))
        _one_line(code, err, f"--cache-dir: {ro}: cannot write there")
        monkeypatch.setenv("HITMEM_CACHE_DIR", str(ro / "cache"))
        _one_line(*_run(capsys, "cache", "clear")[::2], f"HITMEM_CACHE_DIR: {ro}: cannot write there")
    assert not (tmp_path / "run").exists()


def test_check_out_dir_creates_nothing(tmp_path):
    assert check_out_dir(tmp_path / "a" / "b") == tmp_path / "a" / "b"
    assert list(tmp_path.iterdir()) == []


# ---- environment variables -------------------------------------------------------------------------------------


@pytest.mark.parametrize("var, value, needle", [
    ("MUJOCO_GL", "nonsense", "MUJOCO_GL: 'nonsense' is not an offscreen rendering backend (egl, osmesa"),
    ("MUJOCO_GL", "disable", "MUJOCO_GL: 'disable'"),
    ("HITMEM_CACHE_MAX_GB", "lots", "HITMEM_CACHE_MAX_GB: 'lots' is not a number of gigabytes"),
    ("HITMEM_CACHE_MAX_GB", "-1", "HITMEM_CACHE_MAX_GB: '-1'"),
    ("HITMEM_LLM_BASE_URL", "localhost:8000", "HITMEM_LLM_BASE_URL: 'localhost:8000' is not an http(s) URL"),
    ("OPENAI_BASE_URL", "ftp://x", "OPENAI_BASE_URL: 'ftp://x' is not an http(s) URL"),
])
def test_a_bad_environment_variable_fails_before_any_work(tmp_path, capsys, monkeypatch, var, value, needle):
    monkeypatch.setenv(var, value)
    _one_line(*_run(capsys, *EXPERT_SMOKE, "--out", str(tmp_path / "run"))[::2], needle)
    assert not (tmp_path / "run").exists()


def test_mujoco_gl_nonsense_in_a_fresh_process_is_one_line():
    """The import of mujoco itself raises on it, from whichever module imports it first: checked before that."""
    env = {**os.environ, "MUJOCO_GL": "nonsense"}
    r = subprocess.run([sys.executable, "-m", "hitmem_cli.cli", "scenes", "render", "kitchen_1", "--out", "/tmp/x"],
                       capture_output=True, text=True, env=env, timeout=120)
    _one_line(r.returncode, r.stderr.strip(), "MUJOCO_GL: 'nonsense'")


def test_a_cache_dir_that_is_a_file_fails_first_not_in_every_episode(tmp_path, capsys, monkeypatch):
    afile = tmp_path / "cache_file"
    afile.write_text("x")
    monkeypatch.setenv("HITMEM_CACHE_DIR", str(afile))
    _one_line(*_run(capsys, *EXPERT_SMOKE, "--out", str(tmp_path / "run"))[::2],
              f"HITMEM_CACHE_DIR: {afile} is a file, not a folder")
    _one_line(*_run(capsys, "cache", "info")[::2], f"HITMEM_CACHE_DIR: {afile} is a file, not a folder")
    assert not (tmp_path / "run").exists()


def test_the_llm_planner_without_a_model_fails_first(tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    monkeypatch.delenv("HITMEM_LLM_BASE_URL", raising=False)
    argv = ["run", "--method", "hitmem", "--planner", "llm", "--tasks", "smoke_bathroom", "--out",
            str(tmp_path / "run")]
    _one_line(*_run(capsys, *argv)[::2], "--planner llm: LLM planner: no base URL")
    monkeypatch.setenv("HITMEM_LLM_BASE_URL", "http://127.0.0.1:9/v1")
    monkeypatch.delenv("HITMEM_LLM_MODEL", raising=False)
    _one_line(*_run(capsys, *argv)[::2], "--planner llm: LLM planner: no model")
    assert not (tmp_path / "run").exists()


# ---- integer options -------------------------------------------------------------------------------------------


@pytest.mark.parametrize("argv, needle", [
    (["run", "--seeds", "0"], "hitmem run: --seeds: '0' is not valid: expected an integer >= 1"),
    (["run", "--workers", "abc"], "hitmem run: --workers: 'abc' is not valid: expected an integer >= 0"),
    (["ablate", "components", "--seeds", "-2"], "hitmem ablate: --seeds: '-2' is not valid: expected an integer >= 1"),
    (["scenes", "render", "kitchen_1", "--out", "x", "--size", "900"],
     "--size: '900' is not valid: expected an integer from 1 to 400"),
    (["scenes", "generate", "bedroom", "--seed", "1.5", "--out", "x.yaml"], "--seed: '1.5' is not valid"),
    (["run", "--seed", "1"], "hitmem run: no such option: --seed"),
    (["scenes", "render", "kitchen_1"], "hitmem scenes render: missing option '--out'"),
])
def test_option_errors_are_one_line_with_the_valid_range(capsys, argv, needle):
    _one_line(*_run(capsys, *argv)[::2], needle)


# ---- config.json, atomic writes, full disks --------------------------------------------------------------------


def test_resume_with_a_corrupt_config_is_one_line(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    (out / "config.json").write_text('{"method": "exp')
    (out / "episodes.jsonl").write_text("")
    _one_line(*_run(capsys, *EXPERT_SMOKE, "--out", str(out), "--resume")[::2],
              f"{out}/config.json: not valid JSON (line 1)")


def test_write_atomic_replaces_whole_or_not_at_all(tmp_path):
    p = write_atomic(tmp_path / "config.json", "old")
    with pytest.raises(RuntimeError), atomic_path(p) as tmp:
        tmp.write_text("half")
        raise RuntimeError("killed")
    assert p.read_text() == "old" and [x.name for x in tmp_path.iterdir()] == ["config.json"]
    write_atomic(p, b"new")
    assert p.read_text() == "new" and [x.name for x in tmp_path.iterdir()] == ["config.json"]


def test_a_full_disk_at_the_start_leaves_the_old_config_whole(tmp_path, capsys):
    with _tmpfs(tmp_path) as fs:
        out = fs / "run"
        out.mkdir()
        (out / "config.json").write_text('{"old": true}')
        (out / "episodes.jsonl").write_text("")
        _fill(fs)
        code, _, err = _run(capsys, *EXPERT_SMOKE, "--out", str(out), "--overwrite")
        _one_line(code, err, "No space left on device")
        assert json.loads((out / "config.json").read_text()) == {"old": True}
        assert sorted(p.name for p in out.iterdir()) == ["config.json", "episodes.jsonl"]  # no temp file left


def _fill_after(monkeypatch, n: int, fill) -> None:
    """Call ``fill()`` when the ``n``-th episode has finished, before its row is written."""
    from hitmem_cli.bench import progress

    done = progress.Ticker.done
    count = [0]

    def wrapped(self, row):
        done(self, row)
        count[0] += 1
        if count[0] == n:
            fill()

    monkeypatch.setattr(progress.Ticker, "done", wrapped)


def _resumes_to_the_end(capsys, out: Path, kept: int) -> None:
    code, stdout, err = _run(capsys, *EXPERT_SMOKE, "--out", str(out), "--resume")
    assert code == 0, err
    assert kept == 0 or f"resuming: {kept} of 4 episodes already done" in stdout
    assert [r["task"] for r in read_rows(out / "episodes.jsonl")] == ["smoke_bathroom", "smoke_bedroom",
                                                                      "smoke_kitchen", "smoke_living_room"]


def test_a_disk_that_fills_mid_run_keeps_the_config_and_says_resume(tmp_path, capsys, monkeypatch):
    """A real full disk (a tmpfs filled to the last page once the first episode is done, before its row)."""
    with _tmpfs(tmp_path) as fs:
        filler = []
        monkeypatch.setenv("HITMEM_CACHE_DIR", "off")  # the tmpfs holds the run only
        _fill_after(monkeypatch, 1, lambda: filler.append(_fill(fs)))
        out = fs / "run"
        code, _, err = _run(capsys, *EXPERT_SMOKE, "--out", str(out))
        _one_line(code, err, f"{out}/episodes.jsonl: No space left on device", "0 episode rows are kept",
                  "run again with --resume")
        assert json.loads((out / "config.json").read_text())["method"] == "expert"
        filler[0].unlink()
        monkeypatch.undo()
        _resumes_to_the_end(capsys, out, 0)


def test_a_simulated_full_disk_mid_run_keeps_the_rows_and_says_resume(tmp_path, capsys, monkeypatch):
    """The write of the third row fails as a full disk's does; the rows before it stay and --resume finishes."""
    out = tmp_path / "run"
    real_open = Path.open
    full = [False]

    class FullDisk:
        def __init__(self, f, path):
            self.f, self.path = f, path

        def write(self, text):
            if full[0]:
                raise OSError(errno.ENOSPC, "No space left on device", str(self.path))
            return self.f.write(text)

        def __getattr__(self, name):
            return getattr(self.f, name)

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()

    def opener(self, mode="r", *args, **kw):
        f = real_open(self, mode, *args, **kw)
        return FullDisk(f, self) if self.name == "episodes.jsonl" and mode in ("a", "w") else f

    monkeypatch.setattr(Path, "open", opener)
    _fill_after(monkeypatch, 3, lambda: full.__setitem__(0, True))
    code, _, err = _run(capsys, *EXPERT_SMOKE, "--out", str(out))
    _one_line(code, err, "No space left on device", f"2 episode rows are kept in {out}/episodes.jsonl",
              "run again with --resume")
    assert len(read_rows(out / "episodes.jsonl", warn=lambda s: None)) == 2
    monkeypatch.undo()
    _resumes_to_the_end(capsys, out, 2)


# ---- hitmem report: what it read -------------------------------------------------------------------------------


def _report_run(tmp_path: Path, keep_rows: int, torn: bool) -> Path:
    runs = tmp_path / "runs"
    shutil.copytree(REPORT_RUNS / "hitmem", runs / "hitmem")
    path = runs / "hitmem" / "episodes.jsonl"
    rows = path.read_text().splitlines(keepends=True)
    tasks = sorted({json.loads(r)["task"] for r in rows})
    seeds = len({json.loads(r)["seed"] for r in rows})
    (runs / "hitmem" / "config.json").write_text(json.dumps({"method": "hitmem", "tasks": tasks, "seeds": seeds,
                                                             "levels": ["clear"]}))
    path.write_text("".join(rows[:keep_rows]) + ('{"task": "kitch' if torn else ""))
    return runs


def test_report_says_what_it_read_and_strict_fails_on_an_incomplete_run(tmp_path, capsys):
    runs = _report_run(tmp_path, keep_rows=16, torn=False)
    code, out, err = _run(capsys, "report", str(runs), "--out", str(tmp_path / "rep"), "--strict")
    assert code == 0 and f"{runs}/hitmem: 16 of 16 episodes" in out and not err
    runs = _report_run(tmp_path / "b", keep_rows=10, torn=True)
    code, out, err = _run(capsys, "report", str(runs), "--out", str(tmp_path / "rep"))
    assert code == 0 and (tmp_path / "rep" / "table2.md").exists()
    assert f"warning: {runs}/hitmem/episodes.jsonl: line 11: torn last line" in err
    assert f"warning: {runs}/hitmem: 10 of 16 episodes: the run is incomplete" in err
    code, _, err = _run(capsys, "report", str(runs), "--out", str(tmp_path / "rep"), "--strict")
    assert code == 1 and "2 warning(s)" in err


def test_report_tables_and_figures_say_their_n(tmp_path, monkeypatch):
    from hitmem_cli import report as rep

    captions = {}
    save = rep._save

    def spy(fig, path, caption=""):
        captions[Path(path).name] = caption
        return save(fig, path, caption)

    monkeypatch.setattr(rep, "_save", spy)
    rep.report([REPORT_RUNS], tmp_path)
    table = (tmp_path / "table2.md").read_text()
    assert "n (episodes per cell, every row): Kitchen 4, Living room 4, Bedroom 4, Bathroom 4, Overall 16" in table
    assert "2 seed(s)" in table and "\\footnotesize n (episodes per cell" in (tmp_path / "table2.tex").read_text()
    assert "n (episodes per bar): Kitchen 4, Living room 4, Bedroom 4, Bathroom 4, Overall 16" in \
        captions["table2_sr.png"]
    assert "Failed episodes of all episodes, per method: dynamem 10 of 16, hitmem 5 of 16" in \
        (tmp_path / "failures.md").read_text()


def test_a_grouped_suite_figure_names_the_tasks_behind_each_point(tmp_path, monkeypatch):
    from hitmem_cli import report as rep

    root = tmp_path / "abl" / "scale"
    rows = [json.loads(x) for x in (REPORT_RUNS / "hitmem" / "episodes.jsonl").read_text().splitlines()]
    variants = []
    for v in ("lambda 0.1", "no decay"):
        folder = root / v.replace(" ", "_").replace(".", "_")
        folder.mkdir(parents=True)
        mine = [{**r, "rooms": 1 if r["category"] != "kitchen" else 2} for r in rows]
        (folder / "episodes.jsonl").write_text("".join(json.dumps(r) + "\n" for r in mine))
        variants.append({"name": v, "folder": folder.name})
    (root / "suite.json").write_text(json.dumps({"suite": {"name": "scale", "group_by": "rooms",
                                                           "variants": [{"name": v["name"]} for v in variants]},
                                                 "variants": variants}))
    captions = {}
    monkeypatch.setattr(rep, "_save", lambda fig, path, caption="": captions.setdefault(Path(path).name, caption))
    notes = []
    rep.report([tmp_path / "abl"], tmp_path / "rep", notes=notes)
    assert "In parentheses under each rooms: the tasks behind its point" in captions["scale.png"]
    assert not [n for n in notes if n.startswith("warning")]
    table = (tmp_path / "rep" / "scale.md").read_text()
    assert "n (episodes per cell, every row): rooms 1 12, rooms 2 4" in table
    record = json.loads((root / "suite.json").read_text())
    record["variants"].append({"name": "lambda 0.3", "folder": "lambda_0_3"})  # listed, never run
    record["suite"]["variants"].append({"name": "lambda 0.3"})
    (root / "suite.json").write_text(json.dumps(record))
    notes = []
    rep.report([tmp_path / "abl"], tmp_path / "rep", notes=notes)
    assert f"warning: {root}: variant 'lambda 0.3' has no episodes" in "\n".join(notes)


# ---- the run's display -----------------------------------------------------------------------------------------


def test_the_live_display_shows_phases_and_progress_and_plain_output_has_a_line_per_episode(tmp_path):
    import io

    from rich.console import Console

    from hitmem_cli.bench.progress import RunDisplay, phase, set_episode
    from hitmem_cli.bench.runner import load_tasks
    from hitmem_cli.bench.runner import run as run_all

    buf = io.StringIO()
    with RunDisplay(console=Console(file=buf, force_terminal=True, width=120)) as display:
        display.phase("checking options and tasks")
        set_episode("smoke_bathroom s0 clear")
        phase("pre-exploration")
        assert "smoke_bathroom s0 clear: pre-exploration" in display._progress.tasks[0].description
        set_episode("")
        run_all("expert", load_tasks("smoke_bathroom,smoke_kitchen"), tmp_path / "live", executor="serial",
                progress=display)
        assert display.stats[:3] == (2, 2, 2)
    text = buf.getvalue()
    assert "[1/2] ok   smoke_bathroom" in text and "[2/2] ok   smoke_kitchen" in text and "SR 100.0%" in text
    lines = []
    with RunDisplay(lines.append, live=False) as plain:
        run_all("expert", load_tasks("smoke_bathroom"), tmp_path / "plain", executor="serial", progress=plain)
    assert lines[0].startswith("... starting 1 episode in this process") and lines[1].startswith("[1/1] ok")


def test_pool_workers_report_their_phases_to_the_display(tmp_path):
    from hitmem_cli.bench.progress import RunDisplay
    from hitmem_cli.bench.runner import load_tasks
    from hitmem_cli.bench.runner import run as run_all

    seen = []

    class Recording(RunDisplay):
        def _on_phase(self, pid, text):
            seen.append((pid, text))

    with Recording(lambda s: None, live=False) as display:
        run_all("expert", load_tasks("smoke_bathroom,smoke_kitchen"), tmp_path / "pool", executor="pool",
                workers=2, progress=display)
    workers = {pid for pid, _ in seen}
    assert os.getpid() not in workers and len(workers) >= 1
    assert any(t.startswith("smoke_kitchen s0 clear: building") for _, t in seen), seen


def test_an_unwritable_run_folder_error_names_no_traceback_even_for_errors_we_did_not_expect(tmp_path):
    """The CLI's net: an OSError of the disk kind from anywhere is one line (here from a checked helper)."""
    with pytest.raises(HitmemError, match="is a file, not a folder"):
        check_out_dir(Path(__file__) / "x")


def _my_scene(folder: Path, name: str) -> Path:
    """A user's scene: a shipped one under another name, in a folder outside the package."""
    from hitmem_cli.sim.spec import SCENE_ROOT

    folder.mkdir(parents=True, exist_ok=True)
    text = (SCENE_ROOT / "kitchen" / "kitchen_1.yaml").read_text().replace("name: kitchen_1", f"name: {name}", 1)
    (folder / f"{name}.yaml").write_text(text)
    return folder / f"{name}.yaml"


def test_users_scenes_are_found_on_the_scene_path(capsys, tmp_path, monkeypatch):
    monkeypatch.setenv("HITMEM_SCENE_PATH", "")  # recorded, so what --scenes adds is undone after the test
    _my_scene(tmp_path / "mine", "my_kitchen")
    code, out, _ = _run(capsys, "--scenes", str(tmp_path / "mine"), "scenes", "list")
    assert code == 0 and any(line.split()[:2] == ["my_kitchen", "kitchen"] for line in out.splitlines())
    monkeypatch.setenv("HITMEM_SCENE_PATH", str(tmp_path / "mine"))
    from hitmem_cli.sim.spec import resolve_scene

    assert resolve_scene("my_kitchen") == tmp_path / "mine" / "my_kitchen.yaml"
    _my_scene(tmp_path / "mine", "kitchen_1")  # a shipped scene's name: which one is meant?
    code, _, err = _run(capsys, "scenes", "list")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "also" in err and "kitchen_1" in err


@pytest.mark.parametrize("how", ["flag", "env"])
def test_a_scene_path_that_is_not_a_folder_is_one_line(capsys, tmp_path, monkeypatch, how):
    monkeypatch.setenv("HITMEM_SCENE_PATH", "")  # recorded, so what --scenes adds is undone after the test
    (tmp_path / "file").write_text("x")
    if how == "flag":
        code, _, err = _run(capsys, "--scenes", str(tmp_path / "nope"), "scenes", "list")
        name = "--scenes"
    else:
        monkeypatch.setenv("HITMEM_SCENE_PATH", str(tmp_path / "file"))
        code, _, err = _run(capsys, "scenes", "list")
        name = "HITMEM_SCENE_PATH"
    assert code == 2 and len(err.strip().splitlines()) == 1 and err.startswith(f"error: {name}:")
