"""One Dyna episode: start poses, the external agent's script at its triggers, the ego's actions, the verdict.

``Episode`` wraps a :class:`DynaEnv` for one task. Construction resets the env; a method may then pre-explore
(its ego steps count) before :meth:`Episode.start` begins execution. The ego acts through :meth:`Episode.step`;
the episode fires any external-agent burst that is due (``before_start`` at :meth:`start`, ``at_step`` before the
ego action that follows the n-th execution step, ``after_subgoal`` when the ego's controller reports sub-goal k
done). The human's every low-level step advances the shared clock while the ego stands still and keeps rendering,
so the ego may see the human for part of the walk: the ticks with at least ``SEEN_PX`` human pixels are counted
per burst, and every frame (the ego's and the human's ticks alike) goes to ``on_frame`` when one is given, so a
method perceives continuously.

Ground truth is read here for the verdict only (goal conditions, displacement bookkeeping, whether what the ego
picked up was a task object).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from ..sim.actions import Action
from ..sim.env import DynaEnv, Observation
from .protocol import budgets
from .spec import GoalCondition, TaskSpec

SEEN_PX = 50


@dataclass
class BurstRecord:
    """What one external-agent burst did."""

    kind: str
    object: str
    trigger: str
    ticks: int = 0
    seen_ticks: int = 0  # ticks during which the ego saw the human (>= SEEN_PX pixels)
    ok: bool = True
    reason: str = ""
    # where the object went (ground truth, for slicing results by the kind of change; no method reads it):
    source: str = ""  # what it was on or in before ("" when nothing)
    dest: str = ""  # and after
    moved_m: float = 0.0  # how far its origin moved
    other_room: bool = False  # its room changed
    put_seen: bool = False  # the ego's frame showed the object (>= SEEN_PX pixels) as the human put it down
    seen_from_source: bool = False  # a look at the old place (from GoToObject's standing cells) sees it now


@dataclass
class EpisodeResult:
    """One row of episodes.jsonl."""

    task: str
    scene: str
    category: str
    method: str
    seed: int
    instruction_level: str
    rooms: int = 1  # rooms in the scene, a corridor not counted (the scalability study groups by it)
    success: bool = False
    goal_met: int = 0
    goal_total: int = 0
    steps: int = 0  # ego low-level steps, exploration included
    exploration_steps: int = 0
    expert_steps: int = 0
    spl: float = 0.0
    spl_exec: float = 0.0  # SPL over the execution steps only (pre-exploration left out)
    wall_s: float = 0.0
    error: str = ""
    failure: str = ""
    displacement_seen: bool = False
    bursts: list[dict] = field(default_factory=list)
    wrong_picks: int = 0  # successful PickupObject of an object that is not one of the task's targets
    method_info: dict = field(default_factory=dict)  # per-method records (phases, planner, relocation, ...)
    timing: dict = field(default_factory=dict)  # wall-clock figures besides wall_s (differ from run to run), and
    # the frames the episode rendered (frames, render_s: the controller's; bench_run.py measures them)

    def to_json(self) -> dict:
        return asdict(self)


def goal_status(env: DynaEnv, goal: list[GoalCondition]) -> list[bool]:
    """Which goal conditions hold in the current ground-truth state."""
    w = env.world
    out = []
    for g in goal:
        if g.on or g.in_:
            rec = g.on or g.in_
            chain, cur = [], g.object
            while cur in w.parent:  # on/in counts through containers: an apple in a bowl in the fridge is in it
                cur = w.parent[cur]
                chain.append(cur)
            if rec not in w.catalog:  # a category: any instance of it (GoalCondition)
                chain = [w.catalog.entries[c].category for c in chain]
            out.append(rec in chain and g.object not in w.holder)
        elif g.open is not None:
            out.append(w.is_open(g.object) == g.open)
        else:
            out.append((w.held_by("ego") == g.object) == g.held)
    return out


def spl(success: bool, expert_steps: int, steps: int) -> float:
    """Success weighted by (step) path length: S * L* / max(T, L*)."""
    if not success or expert_steps <= 0:
        return 0.0
    return expert_steps / max(steps, expert_steps)


class Episode:
    """Runs one task in an environment; the ego's controller calls :meth:`step` and :meth:`subgoal_done`."""

    def __init__(self, env: DynaEnv, task: TaskSpec, *, max_steps: int | None = None, start: bool = True,
                 on_frame: Callable[[Observation], None] | None = None):
        if max_steps is None:  # the task's limit: 500, or scaled with the house from version 4 on
            max_steps = budgets(task, env.scene).max_steps
        self.env, self.task, self.max_steps, self.on_frame = env, task, max_steps, on_frame
        opts = {}
        for agent in ("ego", "human"):
            pose = getattr(task, agent)
            if pose is not None:
                opts[f"{agent}_pose"] = (*pose.position, pose.heading_deg, pose.horizon_deg)
        self.obs, _ = env.reset(options=opts)
        self._human_index = env.scene.catalog.index["human"]
        self._pending = list(range(len(task.external_agent)))
        self.bursts: list[BurstRecord] = []
        self.subgoals_done = 0
        self.wrong_picks = 0
        self._targets = set(task.targets.values())
        self.started_at: int | None = None
        if start:
            self.start()

    def start(self) -> None:
        """Execution begins (after any pre-exploration): ``before_start`` bursts fire, ``at_step`` counts from here."""
        if self.started_at is not None:
            raise RuntimeError("the episode has already started")
        self.started_at = self.steps
        self._fire(lambda t: t.before_start)

    @property
    def steps(self) -> int:
        return self.env.log.ego_steps

    @property
    def out_of_steps(self) -> bool:
        return self.steps >= self.max_steps

    @property
    def execution_steps(self) -> int:
        """Ego steps since :meth:`start` (0 before it)."""
        return 0 if self.started_at is None else self.steps - self.started_at

    def step(self, action: Action, *, privileged: bool = False):
        """One ego action (after any due external-agent burst). Returns env.step's tuple."""
        if self.started_at is not None:
            self._fire(lambda t: t.at_step is not None and self.execution_steps >= t.at_step)
        out = self.env.step(action, privileged=privileged, max_steps=self.max_steps - self.steps)
        self.obs = out[0]
        info = out[4]
        if action.name == "PickupObject" and info["success"] and self.env.world.held_by("ego") not in self._targets:
            self.wrong_picks += 1
        self._feed(info["frames"])
        return out

    def _feed(self, frames: list[Observation]) -> None:
        if self.on_frame is not None:
            for f in frames:
                self.on_frame(f)

    def subgoal_done(self) -> None:
        """The ego's controller finished its current sub-goal; bursts waiting for it fire now."""
        self.subgoals_done += 1
        k = self.subgoals_done
        self._fire(lambda t: t.after_subgoal == k)

    def _fire(self, due) -> None:
        for i in list(self._pending):
            d = self.task.external_agent[i]
            if not due(d.trigger):
                continue
            self._pending.remove(i)
            rec = BurstRecord(d.kind, d.object, d.trigger.describe())
            w = self.env.world
            source, start, room = w.parent.get(d.object, ""), w.position(d.object), w.room_of(d.object)
            index = self.env.scene.catalog.index[d.object]
            for name, oid in d.actions:
                obs, _, _, _, info = self.env.step(Action(name, agent="human", object_id=oid))
                frames: list[Observation] = info["frames"]
                rec.ticks += len(frames)
                rec.seen_ticks += sum(int(np.count_nonzero(f.seg == self._human_index) >= SEEN_PX) for f in frames)
                if name == "PutObject" and info["success"] and frames:
                    rec.put_seen = rec.put_seen or int(np.count_nonzero(frames[-1].seg == index)) >= SEEN_PX
                self.obs = obs
                self._feed(frames)
                if not info["success"]:
                    rec.ok, rec.reason = False, f"{name} {oid}: {info['reason']}"
                    break
            rec.source, rec.dest = source, w.parent.get(d.object, "")
            rec.moved_m = round(float(np.linalg.norm(w.position(d.object) - start)), 3)
            rec.other_room = w.room_of(d.object) != room
            rec.seen_from_source = bool(source) and self.env.rules.seen_from_place(d.object, source)
            self.bursts.append(rec)

    def finish(self, method: str, seed: int, level: str, *, exploration_steps: int = 0, wall_s: float = 0.0,
               error: str = "", failure: str = "", method_info: dict | None = None,
               timing: dict | None = None) -> EpisodeResult:
        """Judge the final state and make the row. Bursts whose trigger never came (the ego stopped first) do
        not happen. A failed episode in which the ego picked up a non-target object is a "wrong object" failure."""
        status = goal_status(self.env, self.task.goal)
        success = all(status) and not error
        if not success and self.wrong_picks and failure != "error":
            failure = f"wrong object ({failure})" if failure else "wrong object"
        steps = self.steps
        expert = self.task.expert_steps or 0
        return EpisodeResult(
            task=self.task.id, scene=self.task.scene, category=self.task.category, method=method, seed=seed,
            instruction_level=level, rooms=self.env.scene.spec.room_count, success=success,
            goal_met=int(sum(status)), goal_total=len(status),
            steps=steps, exploration_steps=exploration_steps, expert_steps=expert,
            spl=round(spl(success, expert, steps), 6),
            spl_exec=round(spl(success, expert, steps - exploration_steps), 6),
            wall_s=round(wall_s, 3), error=error, failure="" if success else (failure or "goal not reached"),
            displacement_seen=any(b.seen_ticks > 0 for b in self.bursts),
            bursts=[asdict(b) for b in self.bursts], wrong_picks=self.wrong_picks, method_info=method_info or {},
            timing=timing or {})


class Stopwatch:
    def __init__(self):
        self.t0 = time.perf_counter()

    @property
    def seconds(self) -> float:
        return time.perf_counter() - self.t0
