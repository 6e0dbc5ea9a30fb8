"""Dyna task files: the YAML schema, ``include:`` inheritance, and checks against the task's scene.

A task names its scene, the starting poses of the ego and the external agent, the instruction in three wordings
(clear / medium / vague), the gold sub-goals (``[Pick, Book]``, ``[Put, Book, Sofa]``, ``[Open, Fridge]``), the
external agent's script with its triggers, the goal conditions, and the expert's high-level action sequence (one
block per sub-goal) with the minimum execution steps it takes. Object ids are the scene's ground truth: they are
read by the simulator, the external agent, the expert and the metrics, never by a method.

``include: [path, ...]`` merges other YAML files under this one (paths relative to the including file; mappings
merge recursively, this file wins; lists are replaced). Errors are one line, ``<file>: <field>: <problem>``.
"""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ..vocabulary import CATEGORIES, can_place, suggest
from ..yamlio import OneLineError, read_yaml, validate_model

TASK_ROOT = Path(__file__).resolve().parents[2] / "tasks"
BENCHMARK_VERSION = 5  # the newest task set this toolkit reads: 1 the Dyna tasks, 2 the generalization tasks,
DYNA_V2 = 3  # 3 the Dyna v2 properties (hitmem tasks draft writes them; the committed set: issue 19),
DYNA_HOUSES = 4  # 4 the generated house set: v2's properties, step budgets scaled with the floor (bench.protocol)
HOUSES_V5 = 5  # 5 the house set redrafted: v4's rules, every displacement kind across the houses, moves unseen
LEVELS = ("clear", "medium", "vague")
SUBGOAL_ARITY = {"Pick": 1, "Put": 2, "Open": 1, "Close": 1}
AGENT_ACTIONS = ("GoToObject", "PickupObject", "PutObject", "OpenObject", "CloseObject")
DISPLACEMENTS = ("other_carrier", "near_original", "closed_receptacle", "moved_receptacle", "other_room")
_ID = re.compile(r"^[a-z][a-z0-9_]*$")


class TaskError(OneLineError):
    """A bad task file or task name; one line naming the file and the field."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True, allow_inf_nan=False)


class Pose(_Strict):
    position: tuple[float, float] = Field(description="x, y in metres: a free 0.25 m grid point")
    heading_deg: Literal[0, 90, 180, 270] = 0
    horizon_deg: Literal[-30, 0, 30, 60] = 0


class Trigger(_Strict):
    """When the external agent acts: before the ego starts, after sub-goal k (1-based) is done, or at ego step n."""

    before_start: bool = False
    after_subgoal: int | None = Field(None, ge=1)
    at_step: int | None = Field(None, ge=1)

    @model_validator(mode="after")
    def _exactly_one(self):
        if self.before_start + (self.after_subgoal is not None) + (self.at_step is not None) != 1:
            raise ValueError("give exactly one of before_start, after_subgoal, at_step")
        return self

    def describe(self) -> str:
        if self.before_start:
            return "before_start"
        return f"after_subgoal:{self.after_subgoal}" if self.after_subgoal else f"at_step:{self.at_step}"


AgentAction = tuple[Literal["GoToObject", "PickupObject", "PutObject", "OpenObject", "CloseObject"], str]
# the expert may also tilt its camera when a target is not in view (the id names what it looks for)
ExpertAction = tuple[Literal["GoToObject", "PickupObject", "PutObject", "OpenObject", "CloseObject", "LookUp",
                             "LookDown"], str]


class Displacement(_Strict):
    """One burst of the external agent: what it does (ground-truth actions) and what kind of change it makes."""

    trigger: Trigger
    kind: Literal["other_carrier", "near_original", "closed_receptacle", "moved_receptacle", "other_room"]
    object: str = Field(description="the task-relevant object that ends up somewhere else")
    actions: list[AgentAction] = Field(min_length=1)
    seen_in_expert_run: bool | None = Field(
        None, description="whether the ego saw the human during this burst when the expert ran the task "
                          "(episodes record it per run: it depends on where the ego is at the trigger)")


class GoalCondition(_Strict):
    """One condition on the final state: ``object`` on/in a receptacle (directly or inside something on it),
    ``open`` true/false, or ``held`` (by the ego) true/false. ``on`` / ``in`` name an object id, or a category
    (``CounterTop``: any of the scene's counters), as ALFRED's goals name a receptacle class
    (``pick_and_place_simple-Mug-None-Shelf``): Dyna v2 writes the category where the scene has several of it, since
    the instruction ("put it on the counter") does not say which, and the fresh-oracle probe found the body
    putting the bread on the counter in front of it while the goal named another (kitchen_1_v3_t2)."""

    object: str
    on: str | None = None
    in_: str | None = Field(None, alias="in")
    open: bool | None = None
    held: bool | None = None

    @model_validator(mode="after")
    def _exactly_one(self):
        if sum(v is not None for v in (self.on, self.in_, self.open, self.held)) != 1:
            raise ValueError("give exactly one of on, in, open, held")
        return self

    def describe(self) -> str:
        if self.on or self.in_:
            return f"{self.object} {'on' if self.on else 'in'} {self.on or self.in_}"
        if self.open is not None:
            return f"{self.object} {'open' if self.open else 'closed'}"
        return f"{self.object} {'held' if self.held else 'not held'}"


class Instructions(_Strict):
    clear: str = Field(min_length=5)
    medium: str = Field(min_length=5)
    vague: str = Field(min_length=5)


class TaskSpec(_Strict):
    id: str
    benchmark_version: int = Field(ge=1)
    scene: str
    category: Literal["kitchen", "living_room", "bedroom", "bathroom", "house"]
    ego: Pose | None = Field(None, description="start pose; the scene's ego_spawn if absent")
    human: Pose | None = Field(None, description="start pose; the scene's human_spawn if absent")
    instructions: Instructions
    subgoals: list[list[str]] = Field(min_length=1, max_length=6, description="gold: [Pick, Book], [Put, Book, Sofa]")
    targets: dict[str, str] = Field(description="gold category -> scene object id it means in this task")
    external_agent: list[Displacement] = Field(min_length=1)
    goal: list[GoalCondition] = Field(min_length=1)
    expert: list[list[ExpertAction]] = Field(description="high-level actions, one block per sub-goal")
    expert_steps: int | None = Field(None, ge=1, description="minimum execution steps (low-level), from the expert")
    notes: str = ""
    source: str = Field("", exclude=True)

    def objects(self) -> set[str]:
        """Every scene object id the task mentions."""
        ids = set(self.targets.values()) | {g.object for g in self.goal}
        ids |= {g.on or g.in_ for g in self.goal if (g.on or g.in_) and (g.on or g.in_) not in CATEGORIES}
        ids |= {d.object for d in self.external_agent} | {a[1] for d in self.external_agent for a in d.actions}
        ids |= {a[1] for block in self.expert for a in block}
        return ids


def json_schema() -> str:
    """The task schema as JSON Schema (``hitmem tasks schema``)."""
    schema = TaskSpec.model_json_schema(by_alias=True)
    schema["properties"]["include"] = {"type": "array", "items": {"type": "string"},
                                       "description": "YAML files merged under this one"}
    return json.dumps(schema, indent=2)


# ---- loading ---------------------------------------------------------------------------------------------------


def read_task_yaml(path: Path, stack: tuple[Path, ...] = ()) -> dict:
    """A task file as a mapping with its includes merged (``stack``: the including files, for cycle errors)."""
    if path in stack:
        raise TaskError(f"{stack[-1]}: include: cycle through {path}")
    data = read_yaml(path, TaskError, where=f"{stack[-1]}: include" if stack else None)
    if not isinstance(data, dict):
        raise TaskError(f"{path}: top level: must be a mapping, got {type(data).__name__}")
    includes = data.pop("include", [])
    if isinstance(includes, str):
        includes = [includes]
    if not isinstance(includes, list) or not all(isinstance(i, str) and i.strip() and "\0" not in i for i in includes):
        raise TaskError(f"{path}: include: must be a list of file paths")
    merged: dict = {}
    for inc in includes:
        merged = _merge(merged, read_task_yaml((path.parent / inc).resolve(), (*stack, path)))
    return _merge(merged, data)


def _merge(base: dict, top: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in top.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


def parse_task(data: dict, source: str = "<task>") -> TaskSpec:
    task = validate_model(TaskSpec, data, source, TaskError, "task")
    _check_self(task)
    return task


def load_task_file(path: str | Path) -> TaskSpec:
    """Read, merge includes and validate one task file (the scene checks come with :func:`check_against_scene`)."""
    path = Path(path)
    task = parse_task(read_task_yaml(path), str(path))
    if task.id != path.stem:
        raise TaskError(f"{path}: id: '{task.id}' must equal the file name '{path.stem}'")
    return task


def _fail(task: TaskSpec, field: str, msg: str):
    raise TaskError(f"{task.source}: {field}: {msg}")


def _check_self(task: TaskSpec) -> None:
    if not _ID.fullmatch(task.id):
        _fail(task, "id", f"'{task.id}' must be lower_snake_case")
    if task.benchmark_version > BENCHMARK_VERSION:
        _fail(task, "benchmark_version", f"{task.benchmark_version} is newer than this toolkit's {BENCHMARK_VERSION}")
    for i, sg in enumerate(task.subgoals):
        if not sg or sg[0] not in SUBGOAL_ARITY:
            _fail(task, f"subgoals[{i}]", f"verb must be one of {', '.join(SUBGOAL_ARITY)}, got {sg[:1]}")
        if len(sg) != 1 + SUBGOAL_ARITY[sg[0]]:
            _fail(task, f"subgoals[{i}]", f"<{sg[0]}> takes {SUBGOAL_ARITY[sg[0]]} object(s), got {sg[1:]}")
        for cat in sg[1:]:
            if cat not in CATEGORIES:
                _fail(task, f"subgoals[{i}]", f"unknown category '{cat}'.{suggest(cat, CATEGORIES)}")
            if cat not in task.targets:
                _fail(task, "targets", f"no object id given for sub-goal category '{cat}'")
    if len(task.expert) != len(task.subgoals):
        _fail(task, "expert", f"needs one block per sub-goal: {len(task.subgoals)} sub-goals, "
                              f"{len(task.expert)} blocks")
    for i, d in enumerate(task.external_agent):
        if d.trigger.after_subgoal is not None and d.trigger.after_subgoal >= len(task.subgoals):
            _fail(task, f"external_agent[{i}].trigger.after_subgoal",
                  f"{d.trigger.after_subgoal} must be below the number of sub-goals ({len(task.subgoals)})")


def check_against_scene(task: TaskSpec, scene) -> None:
    """Object ids exist with the categories the task claims; placements are allowed; poses are free grid points."""
    cat = scene.catalog
    ids = list(cat.ids)

    def known(field: str, oid: str) -> None:
        if oid not in cat:
            _fail(task, field, f"no object '{oid}' in scene {scene.name}.{suggest(oid, ids)}")

    if task.category != scene.spec.category:
        _fail(task, "category", f"'{task.category}' but scene {scene.name} is a {scene.spec.category}")
    for c, oid in task.targets.items():
        known(f"targets.{c}", oid)
        if cat[oid].category != c:
            _fail(task, f"targets.{c}", f"'{oid}' is a {cat[oid].category}, not a {c}")
    for i, g in enumerate(task.goal):
        known(f"goal[{i}].object", g.object)
        rec = g.on or g.in_
        if rec:
            where = f"goal[{i}].{'on' if g.on else 'in'}"
            if rec in CATEGORIES:  # a receptacle class: the scene must have one
                if not any(cat[o].category == rec for o in ids):
                    _fail(task, where, f"no {rec} in scene {scene.name}")
                rec_cat = rec
            else:
                known(where, rec)
                rec_cat = cat[rec].category
            if not can_place(cat[g.object].category, rec_cat):
                _fail(task, f"goal[{i}]", f"{cat[g.object].category} cannot be placed "
                                          f"{'on' if g.on else 'in'} {rec_cat}")
        if g.open is not None and not cat[g.object].info.openable:
            _fail(task, f"goal[{i}].open", f"'{g.object}' ({cat[g.object].category}) does not open")
    for i, d in enumerate(task.external_agent):
        known(f"external_agent[{i}].object", d.object)
        for k, (_, oid) in enumerate(d.actions):
            known(f"external_agent[{i}].actions[{k}]", oid)
    for b, block in enumerate(task.expert):
        for k, (_, oid) in enumerate(block):
            known(f"expert[{b}][{k}]", oid)
    grid = scene.grid
    for field in ("ego", "human"):
        pose = getattr(task, field)
        if pose is None:
            continue
        i, j = grid.cell_of(*pose.position)
        if (not grid.in_bounds(i, j) or not grid.is_free(i, j)
                or not all(abs(a - b) < 1e-6 for a, b in zip(grid.center(i, j), pose.position, strict=True))):
            _fail(task, f"{field}.position", f"{pose.position} is not a free grid point of {scene.name}")


def task_files(root: Path = TASK_ROOT) -> dict[str, Path]:
    """Task files by id below ``root`` (files whose names start with '_' are include fragments)."""
    return {p.stem: p for p in sorted(root.rglob("*.yaml")) if not p.name.startswith("_")}


def resolve_tasks(selector: str, root: Path = TASK_ROOT) -> list[Path]:
    """Task files for a selector: 'all' (every folder, generalization included), a task set ('dyna': Dyna v2,
    'dyna-v1': the frozen v1 set; :data:`TASK_SET_ALIASES`), a folder under tasks/ ('smoke', 'houses',
    'generalization'), a folder or file path, a glob over ids ('kitchen_1_*'), an id, or several
    of these joined by commas (in order, without repeats)."""
    out: dict[Path, None] = {}
    for part in (s.strip() for s in selector.split(",")):
        if part:
            out.update(dict.fromkeys(_resolve_one(part, root)))
    if not out:
        raise TaskError("--tasks: nothing selected")
    return list(out)


# task-set names -> folders under tasks/: "dyna" is the current Dyna set (v2, benchmark_version 3, in tasks/dyna_v2/);
# the frozen v1 set keeps its folder tasks/dyna/ and is selected as "dyna-v1", so old runs replay; "houses" is the
# generated house set (benchmark_version 5, tasks/houses_v5/); its frozen first draft (version 4) keeps tasks/houses/
# as "houses-v4"; v1's six house tasks are "houses-v1" (tasks/houses_v1/)
TASK_SET_ALIASES = {"dyna": "dyna_v2", "dyna-v2": "dyna_v2", "dyna-v1": "dyna", "houses": "houses_v5",
                    "houses-v5": "houses_v5", "houses-v4": "houses", "houses-v1": "houses_v1"}


def _resolve_one(part: str, root: Path) -> list[Path]:
    if part == "all":
        return list(task_files(root).values())
    if part in ("heldout-dev", "heldout-test"):  # the Dyna v2 tasks of one half of the held-out wordings
        from .heldout import half_ids

        files = task_files(root)
        return [files[t] for t in half_ids(part.split("-")[1])]
    folder = root / TASK_SET_ALIASES.get(part, part)
    if folder.is_dir():
        return list(task_files(folder).values())
    p = Path(part)
    if p.suffix in (".yaml", ".yml") and p.exists():
        return [p]
    if p.is_dir():
        return list(task_files(p).values())
    files = task_files(root)
    if any(ch in part for ch in "*?["):
        import fnmatch

        hits = [f for tid, f in files.items() if fnmatch.fnmatch(tid, part)]
        if not hits:
            raise TaskError(f"--tasks: no task id matches '{part}'")
        return hits
    if part not in files:
        raise TaskError(f"--tasks: unknown task '{part}'.{suggest(part, files)}")
    return [files[part]]
