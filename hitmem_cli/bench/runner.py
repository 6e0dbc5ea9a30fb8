"""``hitmem run``: expand tasks x seeds x instruction levels for a method, run them, write the results.

Tasks are loaded and checked against their scenes before any episode starts. Episodes are keyed by (task id,
seed, level) and each is fully determined by its key; they run serially, on a local process pool or on Ray
(``executor``, ``workers``: executors.py), one environment per scene per process. Finished episodes are appended
to ``episodes.jsonl`` in key order (a pool's early finishers wait for their predecessors), one whole line each,
flushed and fsynced, so the file is the same whatever the executor and the number of workers (wall times aside)
and a crash loses nothing written before it.
``resume`` keeps the rows of an interrupted run (a torn last line is dropped with a warning) and runs the rest;
the run's ``config.json`` must match. An exception inside an episode becomes an error row and the run goes on.
``summary.csv`` and ``table.md`` are derived from the rows at the end.
"""

from __future__ import annotations

import copy
import json
import os
import sys
import traceback
from collections.abc import Callable
from pathlib import Path

from ..errors import HitmemError
from ..outputs import disk_error, is_disk_error, write_atomic
from .episode import EpisodeResult
from .executors import Executor, SerialExecutor, make_executor
from .methods import method_episode
from .metrics import write_summary
from .progress import Ticker, episode_label, phase, set_episode
from .spec import LEVELS, TaskSpec, check_against_scene, load_task_file, resolve_tasks


def load_tasks(selector: str) -> list[TaskSpec]:
    """Every task the selector names, validated against its (compiled) scene; sorted by id."""
    from ..sim.scene import load_scene

    tasks = sorted((load_task_file(p) for p in resolve_tasks(selector)), key=lambda t: t.id)
    scenes = {}
    for t in tasks:
        if t.scene not in scenes:
            try:
                scenes[t.scene] = load_scene(t.scene)
            except HitmemError as e:
                raise HitmemError(f"{t.source}: scene: {e}") from None
        check_against_scene(t, scenes[t.scene])
    return tasks


def parse_levels(text: str) -> tuple[str, ...]:
    levels = LEVELS if text == "all" else tuple(s.strip() for s in text.split(","))
    bad = [lv for lv in levels if lv not in LEVELS]
    if bad:
        raise HitmemError(f"--instructions: unknown level '{bad[0]}' (clear, medium, vague or all)")
    return levels


def parse_sets(items: list[str]) -> dict:
    """``--set key=value`` pairs as a dict; values parsed as YAML scalars (numbers, booleans, strings)."""
    import yaml

    from ..yamlio import YamlLoader

    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise HitmemError(f"--set: '{item}' must be key=value")
        out[key.strip()] = yaml.load(value, Loader=YamlLoader) if value.strip() else ""
    return out


def check_planner(name: str) -> None:
    """An unknown planner, or the LLM planner without its endpoint and model, fails here in one line, before any
    episode (each episode would otherwise become an error row)."""
    from ..planning import PLANNERS, make_planner

    PLANNERS.get(name)
    if name == "llm":
        try:
            make_planner("llm")
        except HitmemError as e:
            raise HitmemError(f"--planner llm: {e}") from None


def check_method_options(method: str, options: dict) -> None:
    """Fail early (one line) on an unknown method or a ``--set`` parameter the method does not have."""
    from .methods import MemoryMethodEpisode

    fn = method_episode(method)
    if isinstance(fn, MemoryMethodEpisode):
        cls = fn.method_class()
        if options.get("params"):
            from ..agent import noise_config
            from ..perception import get_encoder

            params = dict(options["params"])
            noise_config(options.get("noise", "default"), params)
            cls(get_encoder(), params)
    elif options.get("params"):
        raise HitmemError(f"--set: the {method} method takes no parameters")


# the fields every reader of episodes.jsonl (resume, metrics, report) relies on, with their JSON types
ROW_FIELDS = {"task": str, "method": str, "category": str, "instruction_level": str, "seed": int, "success": bool,
              "goal_met": int, "goal_total": int, "spl": (int, float)}


def episode_key(row: dict) -> tuple[str, int, str]:
    return row["task"], int(row["seed"]), row["instruction_level"]


def read_rows(path: Path, warn: Callable[[str], None] = print) -> list[dict]:
    """The rows of an episodes.jsonl; a torn last line (a run killed mid-write) is dropped with a warning, a
    broken line elsewhere is an error naming the line."""
    rows = []
    lines = path.read_text(errors="replace").splitlines(keepends=True)
    for n, line in enumerate(lines, 1):
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            if n == len(lines) and not line.endswith("\n"):
                warn(f"warning: {path}: line {n}: torn last line (killed mid-write), dropped; its episode reruns")
                break
            raise HitmemError(f"{path}: line {n}: not a JSON row") from None
        bad = next((k for k, t in ROW_FIELDS.items() if not isinstance(row, dict) or not isinstance(row.get(k), t)),
                   None)
        if bad:
            raise HitmemError(f"{path}: line {n}: {bad}: missing or of the wrong type (not an episode row)")
        rows.append(row)
    return rows


def _config(method: str, tasks: list[TaskSpec], seeds: int, levels, options: dict) -> dict:
    return {"method": method, "tasks": [t.id for t in tasks], "seeds": seeds, "levels": list(levels),
            "benchmark_version": sorted({t.benchmark_version for t in tasks}), "options": options}


# one environment per scene per process, kept for the next episode on that scene
_ENVS: dict = {}


def _episode(method: str, task: TaskSpec, seed: int, level: str, options: dict) -> dict:
    """Run one episode in this process; an exception becomes an error row."""
    from ..sim.env import DynaEnv

    fn = method_episode(method)
    set_episode(episode_label(task.id, seed, level))
    try:
        env = _ENVS.get(task.scene)
        if env is None:
            phase(f"building {task.scene}")
            while len(_ENVS) >= 2:  # bound the memory a long run holds: two scenes' environments
                _ENVS.pop(next(iter(_ENVS))).close()
            env = _ENVS[task.scene] = DynaEnv(task.scene, render_rgb=False)
        return fn(env, task, seed=seed, level=level, **copy.deepcopy(options)).to_json()
    except Exception as e:  # one broken episode must not lose the run
        row = EpisodeResult(task.id, task.scene, task.category, method, seed, level, goal_total=len(task.goal),
                            error=f"{type(e).__name__}: {e}", failure="error").to_json()
        row["traceback"] = traceback.format_exc(limit=4)
        return row


def run(method: str, tasks: list[TaskSpec], out: Path, *, seeds: int = 1, levels=("clear",),
        overwrite: bool = False, resume: bool = False, workers: int = 1, progress: Callable[[str], None] = print,
        options: dict | None = None, executor: str | Executor = "auto", address: str | None = None,
        record: Path | None = None) -> tuple[list[dict], str]:
    """Run every (task, seed, level) episode of ``method``; returns the rows written to ``out/episodes.jsonl``
    (in key order, whatever the number of workers) and the SR / SPL / GCR table written to ``out/table.md``.
    ``options`` go to the method's episode function (planner, params, noise). ``resume`` keeps the rows already
    in ``out`` (the run's config must be the same, but for a larger ``seeds`` or more tasks, which extend the run)
    and runs only the missing episodes. ``record``: a folder for
    each episode's video and trace (``hitmem_cli.inspect``; memory methods only); it is an episode option that is
    not part of the run's config, so a run resumes with or without it, and it changes no row field but wall times."""
    method_episode(method)
    if record is not None:
        from ..inspect import check_recordable

        check_recordable(method, "--record")
    runs_on = executor if isinstance(executor, Executor) else make_executor(executor, workers, address)
    options = dict(options or {})
    out = Path(out)
    path = out / "episodes.jsonl"
    config = _config(method, tasks, seeds, levels, options)
    commits = None  # a new run's
    episode_options = options if record is None else {**options, "record": Path(record).absolute()}
    done: dict[tuple, dict] = {}
    if path.exists() and resume:
        old = read_config(out)
        # more seeds or more tasks than the run there had extend it: a (task, seed, level) episode depends on
        # neither the seed count nor the other tasks (their benchmark versions come with them)
        diff = [k for k in config if old.get(k) != config[k] and not _extends(k, old.get(k), config[k])]
        if diff:
            raise HitmemError(f"{out}/config.json: {diff[0]}: the run there was made with "
                              f"{old.get(diff[0])!r}, this one asks for {config[diff[0]]!r}; "
                              f"resume with the same options or choose another --out")
        done = {episode_key(r): r for r in read_rows(path, warn=progress)}
        commits = old.get("commits", ["unknown"])
    elif path.exists() and not overwrite:
        raise HitmemError(f"{path}: exists; choose another --out, pass --resume or --overwrite")
    try:
        rows = _run_rows(method, tasks, out, path, config, done, seeds, levels, episode_options, runs_on, progress,
                         commits)
    except OSError as e:  # a full disk or a folder that stopped taking writes: the rows on disk stay
        if not is_disk_error(e):
            raise
        kept = len(read_rows(path, warn=lambda s: None)) if path.exists() else 0
        raise disk_error(e, f"{kept} episode rows are kept in {path}; free space (or fix the folder) and run again "
                            "with --resume", where=path) from None
    _, _, table = write_summary(rows, out)
    return rows, table


def _extends(key: str, old, new) -> bool:
    """Whether a resumed run's ``key`` only adds to the old run's: more seeds, or tasks (and their versions)."""
    if key == "seeds":
        return isinstance(old, int) and new > old
    if key in ("tasks", "benchmark_version"):
        return isinstance(old, list) and set(old) <= set(new)
    return False


def read_config(out: Path) -> dict:
    """The ``config.json`` of a run folder ({} when there is none); a damaged one is a one-line error."""
    where = Path(out) / "config.json"
    if not where.exists():
        return {}
    try:
        config = json.loads(where.read_text(errors="replace"))
    except json.JSONDecodeError as e:
        raise HitmemError(f"{where}: not valid JSON (line {e.lineno}): the run's options are unknown; choose "
                          "another --out, or --overwrite to start it again") from None
    if not isinstance(config, dict):
        raise HitmemError(f"{where}: not a run config (a JSON object); choose another --out or --overwrite")
    return config


def source_commit() -> str:
    """The commit of the code that runs, for a run's ``config.json``: ``git rev-parse`` of this package's checkout,
    with ``+dirty`` when tracked files differ from it; ``unknown`` outside a git checkout (an installed wheel)."""
    import subprocess

    here = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "-C", str(here), "rev-parse", "--short=12", "HEAD"], capture_output=True,
                             text=True, timeout=10)
        if rev.returncode != 0:
            return "unknown"
        dirty = subprocess.run(["git", "-C", str(here), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return rev.stdout.strip() + ("+dirty" if dirty else "")


def _commits(old, todo: bool) -> list[str]:
    """``config.json``'s ``commits``: the commits of the code that wrote the run's rows, in order. A new run has
    this one; a resumed run with episodes to run adds this one if it is not the last (so rows written by more than
    one commit show in the record); a resumed run with nothing to run keeps the old list (``unknown`` when the run
    was made before runs recorded it)."""
    kept = [c for c in old if isinstance(c, str)] if isinstance(old, list) else ["unknown"]
    if old is not None and not todo:
        return kept
    now = source_commit()
    if old is None:
        return [now]
    return kept if kept and kept[-1] == now else [*kept, now]


def _run_rows(method, tasks, out, path, config, done, seeds, levels, episode_options, runs_on, progress, commits):
    """The body of :func:`run` from the config onwards: returns every row, in key order. ``config.json`` gets
    the command and :func:`_commits` (``commits``: the old run's list when resumed, else None)."""
    keys = [(t.id, s, lv) for t in tasks for s in range(seeds) for lv in levels]
    by_id = {t.id: t for t in tasks}
    wanted = set(keys)
    done = {k: r for k, r in done.items() if k in wanted}
    todo = [k for k in keys if k not in done]
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "config.json", json.dumps({**config, "command": sys.argv,
                                                  "commits": _commits(commits, bool(todo))}, indent=2), fsync=True)
    ticker = Ticker(len(keys), len(done), progress)
    for r in done.values():
        ticker.count(r)
    if done:  # the kept rows, torn line gone, before anything new is appended
        _write_rows(path, [done[k] for k in keys if k in done])
    pending: dict[tuple, dict] = {}
    with path.open("a" if done else "w") as f:  # new rows in key order, each whole, flushed and fsynced
        nxt = 0
        for row in _execute(method, [(by_id[k[0]], k[1], k[2]) for k in todo], episode_options, runs_on,
                            progress):
            pending[episode_key(row)] = row
            ticker.done(row)
            while nxt < len(todo) and todo[nxt] in pending:
                f.write(json.dumps(pending[todo[nxt]], sort_keys=True) + "\n")
                f.flush()
                os.fsync(f.fileno())
                nxt += 1
    pending.update(done)
    rows = [pending[k] for k in keys]
    if done and todo:  # a resumed run ends in key order too
        _write_rows(path, rows)
    for env in _ENVS.values():  # those the episodes run in this process opened
        env.close()
    _ENVS.clear()
    return rows


def _write_rows(path: Path, rows: list[dict]) -> None:
    write_atomic(path, "".join(json.dumps(r, sort_keys=True) + "\n" for r in rows), fsync=True)


def _execute(method: str, jobs: list, options: dict, executor: Executor, progress):
    """Yield finished rows, in any order: from the executor, or in this process for a single episode."""
    if len(jobs) <= 1:
        executor = SerialExecutor()
    say = getattr(progress, "phase", None)
    if jobs and say is not None:
        say(f"starting {executor.describe(len(jobs))}")
    yield from executor.map(_episode, [(method, task, seed, level, options) for task, seed, level in jobs])
