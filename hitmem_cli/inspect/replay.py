"""``hitmem replay``: re-run one episode of a finished run with recording on, and compare it with the stored row.

An episode is a pure function of (task, method config, seed), and recording changes no row field but wall times,
so the replay of a run's episode, made from the run's ``config.json`` (method and options), reproduces the row in
its ``episodes.jsonl``: the report says whether success, steps and the goal fields match, and whether every other
field does too. A mismatch means the code or the task changed since the run (or a bug: episodes must be
deterministic). Bad input (no config.json, a task, seed or level the run does not have) is a one-line error.
"""

from __future__ import annotations

import difflib
import json
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import HitmemError

MATCH_FIELDS = ("success", "steps", "goal_met", "goal_total")
CONFIG_KEYS = ("method", "tasks", "seeds", "levels", "options")
VOLATILE = ("wall_s", "timing")  # differ from run to run


@dataclass
class ReplayReport:
    """The replayed row, the stored one (None when the run has none for the episode) and the files written."""

    task: str
    seed: int
    level: str
    method: str
    row: dict
    stored: dict | None
    files: list[Path] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    @property
    def differences(self) -> list[str]:
        """The MATCH_FIELDS that differ, as "field replayed (stored stored)"."""
        if self.stored is None:
            return []
        return [f"{k} {self.row[k]} (stored {self.stored.get(k)})" for k in MATCH_FIELDS
                if self.row[k] != self.stored.get(k)]

    @property
    def matches(self) -> bool:
        return not self.differences

    def lines(self) -> list[str]:
        r = self.row
        out = [*self.warnings, f"replayed {self.task} seed {self.seed} {self.level} ({self.method}): success "
                               f"{r['success']}, steps {r['steps']}, goal {r['goal_met']}/{r['goal_total']}"]
        if self.stored is None:
            out.append("no stored row for this episode in episodes.jsonl: nothing to compare")
        elif self.differences:
            out.append("differs from the stored row: " + ", ".join(self.differences))
        else:
            other = sorted(k for k in set(r) | set(self.stored) if k not in VOLATILE and r.get(k) !=
                           self.stored.get(k))
            out.append("matches the stored row (success, steps, goal); "
                       + (f"other fields differ: {', '.join(other)}" if other else "so does every other field "
                                                                                  "but wall times"))
        out += [f"wrote {p}" for p in self.files]
        return out


def load_run_config(run_dir: Path) -> dict:
    """A run folder's config.json, checked for the keys a replay needs."""
    path = Path(run_dir) / "config.json"
    if not path.is_file():
        raise HitmemError(f"{path}: not found (not a run folder: hitmem run writes config.json)")
    try:
        cfg = json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise HitmemError(f"{path}: not JSON ({e.msg}, line {e.lineno})") from None
    if not isinstance(cfg, dict):
        raise HitmemError(f"{path}: not a JSON object")
    missing = [k for k in CONFIG_KEYS if k not in cfg]
    if missing:
        raise HitmemError(f"{path}: {missing[0]}: missing")
    return cfg


def _check_episode(cfg: dict, path: Path, task: str, seed: int, level: str) -> None:
    if task not in cfg["tasks"]:
        close = difflib.get_close_matches(task, cfg["tasks"], n=1, cutoff=0.5)
        hint = f" Did you mean: {close[0]}?" if close else f" It has {len(cfg['tasks'])}: {', '.join(cfg['tasks'][:5])}"
        raise HitmemError(f"{path}: tasks: the run has no task '{task}'.{hint}")
    if not 0 <= seed < int(cfg["seeds"]):
        raise HitmemError(f"{path}: seeds: the run has seeds 0..{int(cfg['seeds']) - 1}, not {seed}")
    if level not in cfg["levels"]:
        raise HitmemError(f"{path}: levels: the run has {', '.join(cfg['levels'])}, not '{level}'")


def replay(run_dir: Path, task: str, *, seed: int = 0, level: str = "clear", out: Path | None = None) -> ReplayReport:
    """Re-run (task, seed, level) of the run in ``run_dir`` with recording into ``out`` (default ``run_dir``)."""
    from ..bench.methods import method_episode
    from ..bench.runner import episode_key, load_tasks, read_rows
    from ..sim.env import DynaEnv
    from . import check_recordable, record_paths

    run_dir = Path(run_dir)
    cfg = load_run_config(run_dir)
    cfg_path = run_dir / "config.json"
    _check_episode(cfg, cfg_path, task, seed, level)
    check_recordable(cfg["method"], f"{cfg_path}: method")
    spec = load_tasks(task)[0]
    warnings = []
    if cfg.get("benchmark_version") and spec.benchmark_version not in cfg["benchmark_version"]:
        warnings.append(f"warning: {spec.source}: benchmark_version {spec.benchmark_version} is not the run's "
                        f"{cfg['benchmark_version']}: the task changed since")
    rows_path = run_dir / "episodes.jsonl"
    rows = read_rows(rows_path) if rows_path.is_file() else []
    stored = next((r for r in rows if episode_key(r) == (task, seed, level)), None)
    out = run_dir if out is None else Path(out)
    with DynaEnv(spec.scene, render_rgb=False) as env:
        row = method_episode(cfg["method"])(env, spec, seed=seed, level=level, record=out,
                                            **cfg["options"]).to_json()
    video, trace = record_paths(out, task, seed, level)
    files = [p for p in (video, video.with_suffix(".mp4"), trace) if p.exists()]
    return ReplayReport(task, seed, level, cfg["method"], row, stored, files, warnings)
