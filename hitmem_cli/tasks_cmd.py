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
            scenes[task.scene] = DynaEnv(load_scene(task.scene), render_rgb=False)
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
    """Fill in ``expert`` and ``expert_steps`` of task files by acting them out with ground truth."""
    from .bench.expert import ExpertError, compose_expert
    from .bench.spec import TaskError, parse_task, read_task_yaml
    from .outputs import write_atomic
    from .sim.env import DynaEnv
    from .yamlio import read_yaml

    lines = []
    envs: dict[str, DynaEnv] = {}
    for p in paths:
        raw = read_yaml(Path(p), TaskError)  # the file's own keys, written back with the expert filled in
        data = read_task_yaml(Path(p))
        data["expert"] = [[] for _ in data.get("subgoals", [])]
        task = parse_task(data, str(p))
        env = envs.get(task.scene) or envs.setdefault(task.scene, DynaEnv(task.scene, render_rgb=False))
        try:
            blocks, steps = compose_expert(env, task)
        except ExpertError as e:
            raise HitmemError(f"{p}: expert: {e}") from None
        raw["expert"] = [[list(a) for a in b] for b in blocks]
        raw["expert_steps"] = steps
        write_atomic(p, yaml.safe_dump(raw, sort_keys=False, width=110, default_flow_style=None))
        lines.append(f"{p}: {steps} expert steps")
    return lines


def probe(selector: str, out: Path, *, seeds: int = 1, workers: int = 0, executor: str = "auto",
          resume: bool = False, overwrite: bool = False, noise: str = "default", progress=print) -> dict:
    """``hitmem tasks probe``: run the three probes (``bench.probes``) on the tasks, each in OUT/<probe>, and
    summarize what the task set demands; returns the summary (``bench.probes.summarize``)."""
    from .agent import noise_config
    from .bench.probes import PROBES, summarize
    from .bench.runner import load_tasks
    from .bench.runner import run as run_method
    from .sim.scene import load_scene

    noise_config(noise, {})
    tasks = load_tasks(selector)
    rows = {}
    for name in PROBES:
        progress(f"--- {name} -> {out / name}")
        rows[name] = run_method(name, tasks, out / name, seeds=seeds, overwrite=overwrite, resume=resume,
                                workers=workers, executor=executor, progress=progress,
                                options={"noise": noise})[0]
    scenes = {s: load_scene(s) for s in sorted({t.scene for t in tasks})}
    return summarize(tasks, rows, scenes)
