"""What ``hitmem tasks ...``, ``hitmem run`` and the task half of ``hitmem validate`` do (cli.py only parses)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from .errors import HitmemError


@dataclass(frozen=True)
class TaskSummary:
    id: str
    scene: str
    category: str
    subgoals: int
    levels: list[str]
    displacements: list[str]
    triggers: list[str]
    expert_steps: int | None
    path: str


def list_tasks(selector: str = "dyna") -> list[TaskSummary]:
    """Tasks a selector names ('all' for every task file under tasks/)."""
    from .bench.spec import TASK_ROOT, load_task_file, resolve_tasks, task_files

    paths = list(task_files(TASK_ROOT).values()) if selector == "all" else resolve_tasks(selector)
    out = []
    for p in paths:
        t = load_task_file(p)
        out.append(TaskSummary(t.id, t.scene, t.category, len(t.subgoals), ["clear", "medium", "vague"],
                               [d.kind for d in t.external_agent], [d.trigger.describe() for d in t.external_agent],
                               t.expert_steps, str(p)))
    return out


def show_task(task_id: str) -> str:
    """The task as the toolkit sees it, includes merged, as YAML."""
    from .bench.spec import load_task_file, resolve_tasks

    (path,) = resolve_tasks(task_id)
    task = load_task_file(path)
    return yaml.safe_dump(task.model_dump(by_alias=True, exclude_none=True), sort_keys=False, width=110)


def check_task_file(path: Path, scenes: dict) -> None:
    """Schema, ids against the scene, and the expert: it must reach the goal in exactly ``expert_steps``."""
    from .bench.episode import goal_status
    from .bench.expert import replay_expert
    from .bench.spec import TaskError, check_against_scene, load_task_file
    from .sim.env import DynaEnv
    from .sim.scene import load_scene

    task = load_task_file(path)
    if task.scene not in scenes:
        try:
            scenes[task.scene] = DynaEnv(load_scene(task.scene), render_rgb=False, frames=False)  # reads no frame
        except HitmemError as e:
            raise TaskError(f"{path}: scene: {e}") from None
    env = scenes[task.scene]
    check_against_scene(task, env.scene)
    result = replay_expert(env, task)
    bad = [b for b in result.bursts if not b["ok"]]
    if bad:  # the root cause comes first: a broken human script also spoils the expert's run
        k = next(i for i, b in enumerate(result.bursts) if not b["ok"])
        raise TaskError(f"{path}: external_agent[{k}].actions: {bad[0]['reason']}")
    if not result.success:
        status = [g.describe() for g, ok in zip(task.goal, goal_status(env, task.goal), strict=True) if not ok]
        raise TaskError(f"{path}: expert: the demonstration does not reach the goal ({'; '.join(status)})")
    if task.expert_steps is not None and result.steps != task.expert_steps:
        raise TaskError(f"{path}: expert_steps: {task.expert_steps}, but the demonstration takes {result.steps}")


def is_task_file(path: Path) -> bool:
    """Task files have a 'scene' or 'include' key; scene files have 'rooms'."""
    from .yamlio import YamlLoader

    try:
        data = yaml.load(path.read_text(), Loader=YamlLoader)
    except (OSError, yaml.YAMLError):
        return "tasks" in path.parts
    if not isinstance(data, dict):
        return "tasks" in path.parts
    return "rooms" not in data and ("scene" in data or "include" in data or "subgoals" in data)


def compose(paths: list[Path]) -> list[str]:
    """Fill in ``expert`` and ``expert_steps`` of task files by acting them out with ground truth. The rest of each
    file is kept as written (comments, order, wrapping): only those two keys are replaced, or appended."""
    from .bench.expert import ExpertError, compose_expert
    from .bench.spec import parse_task, read_task_yaml
    from .outputs import write_atomic
    from .sim.env import DynaEnv

    lines = []
    envs: dict[str, DynaEnv] = {}
    for p in paths:
        p = Path(p)
        data = read_task_yaml(p)
        data["expert"] = [[] for _ in data.get("subgoals", [])]  # both recomputed: what the file has is not read
        data.pop("expert_steps", None)
        task = parse_task(data, str(p))
        env = envs.get(task.scene) or envs.setdefault(task.scene, DynaEnv(task.scene, render_rgb=False))
        try:
            blocks, steps = compose_expert(env, task)
        except ExpertError as e:
            raise HitmemError(f"{p}: {e}") from None
        text = _set_top_level(p.read_text(), "expert", expert_yaml(task, blocks))
        write_atomic(p, _set_top_level(text, "expert_steps", f"expert_steps: {steps}\n"))
        lines.append(f"{p}: {steps} expert steps")
    return lines


def expert_yaml(task, blocks: list[list[tuple[str, str]]]) -> str:
    """The ``expert`` key as the committed task files write it (``bench.draft.expert_lines``)."""
    from .bench.draft import expert_lines

    return "\n".join(expert_lines(task.subgoals, blocks)) + "\n"


def _set_top_level(text: str, key: str, block: str) -> str:
    """``text`` (YAML) with the top-level ``key`` (its line and the indented or blank lines under it) replaced by
    ``block``, or ``block`` appended when the key is not there; every other line as it was."""
    lines = text.splitlines(keepends=True)
    at = next((i for i, ln in enumerate(lines) if ln.startswith(f"{key}:")), None)
    if at is None:
        body = text if not text or text.endswith("\n") else text + "\n"
        return body + block
    end = at + 1
    while end < len(lines) and (not lines[end].strip() or lines[end][0] in " \t"):
        end += 1
    while end > at + 1 and not lines[end - 1].strip():  # blank lines before the next key stay
        end -= 1
    return "".join(lines[:at]) + block + "".join(lines[end:])


def probe(selector: str, out: Path, *, seeds: int = 1, workers: int = 0, executor: str = "auto",
          resume: bool = False, overwrite: bool = False, noise: str = "default", progress=print) -> dict:
    """``hitmem tasks probe``: run the three probes (``bench.probes``) on the tasks, each in OUT/<probe>, and
    summarize what the task set demands; returns the summary (``bench.probes.summarize``)."""
    from .agent import noise_config
    from .bench.probes import PROBES
    from .bench.runner import load_tasks
    from .bench.runner import run as run_method

    noise_config(noise, {})
    tasks = load_tasks(selector)
    rows = {}
    for name in PROBES:
        progress(f"--- {name} -> {out / name}")
        rows[name] = run_method(name, tasks, out / name, seeds=seeds, overwrite=overwrite, resume=resume,
                                workers=workers, executor=executor, progress=progress,
                                options={"noise": noise})[0]
    return probe_summary(tasks, rows, seeds=seeds, noise=noise, progress=progress)


def write_probe_summary(out: Path, summary: dict) -> str:
    """``out/probe.json`` and ``out/probe.txt`` (``bench.probes.format_summary``); returns the text."""
    import json

    from .bench.probes import format_summary
    from .outputs import write_atomic

    text = "\n".join(format_summary(summary)) + "\n"
    write_atomic(out / "probe.json", json.dumps(summary, indent=1) + "\n")
    write_atomic(out / "probe.txt", text)
    return text


def probe_summary(tasks, rows: dict[str, list[dict]], *, seeds: int, noise: str, progress=print) -> dict:
    """The probe summary (``bench.probes.summarize``) of the probes' ``rows`` by probe name on ``tasks``, with
    where each picked target can be seen from (ground-truth renders)."""
    from .bench.probes import summarize, target_views
    from .sim.env import DynaEnv
    from .sim.scene import load_scene

    scenes = {s: load_scene(s) for s in sorted({t.scene for t in tasks})}
    views = {}
    progress("... measuring where each picked target can be seen from (ground truth renders)")
    for scene in scenes:
        with DynaEnv(scenes[scene], render_rgb=False) as env:
            views.update({t.id: target_views(env, t) for t in tasks if t.scene == scene})
    return {**summarize(tasks, rows, scenes, views), "seeds": seeds, "noise": noise,
            "tasks_sha256": tasks_digest(tasks)}


def tasks_digest(tasks) -> str:
    """SHA-256 of the tasks as loaded (includes resolved), in id order: a committed probe summary names the exact
    task set it measured."""
    import hashlib

    h = hashlib.sha256()
    for t in sorted(tasks, key=lambda t: t.id):
        h.update(t.model_dump_json().encode())
    return h.hexdigest()
