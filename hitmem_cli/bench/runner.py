"""``hitmem run``: expand tasks x seeds x instruction levels for a method, run them, write the results.

Tasks are loaded and checked against their scenes before any episode starts. Episodes run in a fixed order
(by task id, then seed, then level), one environment per scene; each finished episode is appended to
``episodes.jsonl`` as one line, flushed and fsynced, so a crash loses nothing written before it. An exception
inside an episode becomes an error row and the run goes on. ``summary.csv`` and ``table.md`` are derived from the
rows at the end.
"""

from __future__ import annotations

import json
import os
import sys
import traceback
from collections.abc import Callable
from pathlib import Path

from ..errors import HitmemError
from ..registry import METHODS
from .episode import EpisodeResult
from .metrics import write_summary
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


def run(method: str, tasks: list[TaskSpec], out: Path, *, seeds: int = 1, levels=("clear",),
        overwrite: bool = False, progress: Callable[[str], None] = print) -> tuple[list[dict], str]:
    """Run every (task, seed, level) episode of ``method``; returns the rows written to ``out/episodes.jsonl``
    and the SR / SPL / GCR table written to ``out/table.md``."""
    fn = METHODS.get(method)
    out = Path(out)
    path = out / "episodes.jsonl"
    if path.exists() and not overwrite:
        raise HitmemError(f"{path}: exists; choose another --out or pass --overwrite")
    out.mkdir(parents=True, exist_ok=True)
    (out / "config.json").write_text(json.dumps({
        "method": method, "tasks": [t.id for t in tasks], "seeds": seeds, "levels": list(levels),
        "benchmark_version": sorted({t.benchmark_version for t in tasks}), "command": sys.argv,
    }, indent=2))
    from ..sim.env import DynaEnv

    rows: list[dict] = []
    envs: dict[str, DynaEnv] = {}
    keys = [(t, s, lv) for t in tasks for s in range(seeds) for lv in levels]
    with path.open("w") as f:
        for n, (task, seed, level) in enumerate(keys, 1):
            env = envs.get(task.scene) or envs.setdefault(task.scene, DynaEnv(task.scene, render_rgb=False))
            try:
                row = fn(env, task, seed=seed, level=level).to_json()
            except Exception as e:  # one broken episode must not lose the run
                row = EpisodeResult(task.id, task.scene, task.category, method, seed, level,
                                    goal_total=len(task.goal), error=f"{type(e).__name__}: {e}",
                                    failure="error").to_json()
                row["traceback"] = traceback.format_exc(limit=4)
            f.write(json.dumps(row, sort_keys=True) + "\n")
            f.flush()
            os.fsync(f.fileno())
            rows.append(row)
            verdict = "ok  " if row["success"] else ("ERR " if row["error"] else "fail")
            progress(f"[{n}/{len(keys)}] {verdict} {task.id:<22} seed {seed} {level:<6} steps {row['steps']:>4} "
                     f"(expert {row['expert_steps']}) spl {row['spl']:.2f}")
    for env in envs.values():
        env.close()
    _, _, table = write_summary(rows, out)
    return rows, table
