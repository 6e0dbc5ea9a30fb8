"""The episode controller: the ego's body for every memory method (DESIGN.md, "One episode, end to end").

For one task it runs, in order:

1. Pre-exploration, identical for every method: :class:`~hitmem_cli.explore.FrontierExplorer` from the task's
   start pose and back; every frame goes through perception into the method (phase "explore"). Its steps count.
   The exploration and its percepts are cached, in the process and on disk, per (scene, start poses, seed,
   perception noise, code version, ...), so a second method on the same episode, or a later run, replays the
   same frames (:mod:`hitmem_cli.agent.cache`).
2. Execution starts (the external agent's ``before_start`` bursts fire); from now on every tick's frame, the
   human's included, is perceived and handed to the method (phase "execute", or "manipulate" for the frame that
   follows an object action).
3. The planner turns the instruction into sub-goals; the plan checker repairs what it can.
4. Each sub-goal: ask the method where the target is (``MemoryMethod.search``), walk to a pose that views each
   candidate (``GoToPosition`` on the ego's own map from pre-exploration), look, verify by perception (a detection
   with the target's label near the candidate), report to the method, and act on the target by a pixel of its
   mask. Whatever kind of place the method names (a carrier, a remembered object, a place to look from), the body
   does the same there: a second camera tilt when the place is tall, and a look inside the containers that open
   and are perceived at the place within reach (the carrier itself first when it opens), closing each again
   when the target is not inside. Before, only carrier candidates were opened, so a method that names places
   (DynaMem) never looked into a drawer; the body is now the same for every method. A Pick that fails skips
   the Put of the same object; the rest of the plan goes on.
5. ``Done`` and the verdict (ground truth, in ``bench.episode``), with the per-episode records: steps by phase
   (exploration, navigation, search, manipulation), relocation attempts and whether they found the target,
   visits to ghost entries (memory said the target was there and it was not), the planner's accuracy against the
   gold sub-goals, the failure reason.

The controller reads only observations (images, intrinsics, camera pose, its own pose, whether its action worked)
and perception output; it never calls the simulator with an object id.

An optional ``tracer`` watches the episode without changing it (``hitmem_cli.inspect`` records videos and traces
with one): ``on_frame(obs, percept, phase, ego_map)`` for every perceived frame (phase "explore" and no map during
a live pre-exploration; a cached one replays no frames), ``on_step(action, info, phase)`` after every ego action of
the execution, ``on_candidate(category, candidate, search)`` before each visit, ``on_search(category, kind, entry,
tried)`` when a search ends (``entry`` as in the row's ``searches``, ``tried`` the (candidate, found) pairs) and
``on_subgoal(subgoal, failure)`` when a sub-goal ends ("" when it worked, "skipped" after a failed Pick).
"""

from __future__ import annotations

import dataclasses
import math
from collections import Counter, deque
from dataclasses import dataclass, field

import numpy as np

from ..bench.episode import Episode, EpisodeResult, Stopwatch
from ..bench.progress import phase
from ..bench.protocol import budgets
from ..bench.spec import TaskSpec
from ..explore import EgoMap, FrontierExplorer, step_field
from ..methods.base import MemoryMethod
from ..methods.retrieval import Candidate
from ..perception import Frame, NoiseConfig, Observer, get_encoder
from ..perception.types import Detection, Percept
from ..planning import PlannerError, accuracy, check_plan
from ..planning.types import SubGoal
from ..sim.actions import INTERACT_M, LOOK_STEP_DEG, Action
from ..vocabulary import CATEGORIES, LOOKALIKES
from .cache import ExplorationCache

HEADINGS = (0, 90, 180, 270)
HELD_RADIUS_M = 0.8  # a held object rides about 0.45 m in front of the ego's axis


@dataclass(frozen=True)
class ControllerConfig:
    """Knobs of the ego's body (shared by every method).

    view_min_m / view_max_m: the ego stands this far (horizontal, to the target's box) from what it looks at;
    view_max_m stays inside the 1.5 m reach; standing cells cost their steps plus far_penalty per metre beyond
    view_near_m. verify_radius_m: a detection of the target counts as "there" when its
    centroid is this close to the candidate's box. max_view_tries: standing cells tried per candidate when a
    GoToPosition fails or the place is hidden from where it arrives; after a pose from which it is hidden, poses
    with the same heading within other_side_m of it are skipped (a shelf's side panel hides what its open face
    shows: kitchen_2_v3_t1, found by the fresh-oracle probe). The look into an open container from close by stands
    as near it as the map allows, close_min_m or more from it (a hamper's walls hide its floor from 0.5 m; the
    probe found it, bedroom_2_v3_t2), or from the nearest cell in reach when none is that near (a box on a bed, from
    the bed's edge: bedroom_3_v3_t4). far_bands_m: the bands (metres from the box) of the farther looks, one each:
    the next try after a pose that does not show the place stands in the next band with a pose unlike those
    that did not (a bed before a shelf leaves the nearer bands only its side: bedroom_2_v3_t3; a low cabinet's
    top hides its inside from close by, bathroom_4_v3_t2; a table top what is under it, from 1.3 m:
    living_room_2_v3_t5); a
    container the memory names that perception does not show from here is looked for from the first (a fridge
    right in front fills more than half the frame, and masks that large are dropped: kitchen_3_v3_t3).
    explore_max_steps: the pre-exploration budget; None: the task's (``bench.protocol.budgets``: 200 steps, scaled
    with the house from benchmark version 4 on). tall_m: carriers taller than this get a second look at another
    camera tilt, as every remembered object's place does (a second frame for a small thing perception missed).
    open_to_search: open the containers that open at a visited place (any candidate kind). max_open: at most this
    many containers opened per visit (nearest first, the candidate itself first). step_back: when an opened
    container shows nothing from here, from close by and tilted down, look once more from a pose step_back_m
    (metres) away, at horizon 30 then 60 (from right in front, a cabinet's own shelf or door edge hides its lower
    shelf; the fresh-oracle probe found it, kitchen_1_t5).
    """

    view_min_m: float = 0.25
    close_min_m: float = 0.1
    view_max_m: float = 1.2
    view_near_m: float = 0.6
    far_penalty: float = 8.0  # steps per metre beyond view_near_m
    verify_radius_m: float = 0.5
    max_view_tries: int = 4
    other_side_m: float = 0.75
    explore_max_steps: int | None = None
    tall_m: float = 0.9
    open_to_search: bool = True
    max_open: int = 2
    step_back: bool = True
    step_back_m: tuple[float, float] = (0.45, 1.2)
    far_bands_m: tuple[tuple[float, float], ...] = ((0.8, 1.1), (1.1, 1.4))
    max_candidates: int = 40


@dataclass
class _Records:
    phases: dict[str, int] = field(default_factory=lambda: {"exploration": 0, "navigation": 0, "search": 0,
                                                            "manipulation": 0})
    searches: list[dict] = field(default_factory=list)
    ghost_visits: int = 0
    relocations: int = 0
    relocations_found: int = 0


class StepLimit(Exception):
    """The step limit (500, or the house's from benchmark version 4 on) is spent."""


class Controller:
    """Runs one episode of ``method`` on ``task`` (see the module docstring)."""

    def __init__(self, env, task: TaskSpec, method: MemoryMethod, planner, *, seed: int = 0, level: str = "clear",
                 noise: NoiseConfig | None = None, config: ControllerConfig = ControllerConfig(),  # noqa: B008
                 cache: ExplorationCache | None = None, max_steps: int | None = None, tracer=None):
        self.env, self.task, self.method, self.planner = env, task, method, planner
        self.seed, self.level, self.cfg = seed, level, config
        self.noise = noise if noise is not None else NoiseConfig.default()
        self.cache = cache
        limits = budgets(task, env.scene)
        self.max_steps = limits.max_steps if max_steps is None else max_steps
        self.explore_budget = limits.explore_steps if config.explore_max_steps is None else config.explore_max_steps
        self.tracer = tracer
        self.encoder = get_encoder()
        self.rec = _Records()
        self.phase = "execute"
        self.percept: Percept | None = None
        self.obs = None
        self.ego_map: EgoMap | None = None
        self.held: str | None = None  # the category the ego picked up
        self._picking: str | None = None  # the category of a PickupObject under way
        self._votes = LabelVotes()
        self._watch: tuple | None = None  # (category, box lo, box hi) a visit looks for on its way
        self._sighting: tuple[int, tuple] | None = None  # (pixels, ego pose) of the best in-reach view on the way

    # ---- the episode ---------------------------------------------------------------------------------------

    def run(self) -> EpisodeResult:
        clock = Stopwatch()
        frames0, render0 = self.env.rendered, self.env.render_s
        ep = self.ep = Episode(self.env, self.task, start=False, on_frame=self._on_frame, max_steps=self.max_steps)
        self.obs = ep.obs
        phase("pre-exploration")
        explore_steps = self._pre_explore()
        phase("execution")
        self.rec.phases["exploration"] = explore_steps
        self.observer = Observer(self.noise, encoder=self.encoder, rng=np.random.default_rng([self.seed, 1]))
        self._on_frame(self.env.last_observation)
        ep.start()
        failure, plan_info = "", {}
        instruction = getattr(self.task.instructions, self.level)
        try:
            plan = self.planner.plan(instruction, task=self.task)
            subgoals, repairs = check_plan(plan.subgoals)
            acc = accuracy(subgoals, self.task.subgoals)  # the plan executed, as `hitmem plan-accuracy` scores
            plan_info = {"planner": plan.planner, "plan": [s.describe() for s in subgoals], "repairs": repairs,
                         "plan_exact": acc["exact"], "plan_subgoal_acc": round(acc["subgoal_acc"], 4),
                         "planner_error": plan.error}
            if not subgoals:  # nothing to do is the planner's failure, not the body's ("goal not reached" before)
                failure, plan_info["planner_error"] = "plan error", plan.error or "empty plan"
        except PlannerError as e:
            subgoals = []
            plan_info = {"planner": getattr(self.planner, "name", ""), "planner_error": str(e), "plan_exact": False,
                         "plan_subgoal_acc": 0.0}
            failure = "plan error"
        try:
            failure = self._execute(subgoals) or failure
        except StepLimit:
            failure = "step limit"
        if not ep.out_of_steps:
            self._act(Action("Done"), "manipulation")
        info = {**plan_info, "steps_by_phase": dict(self.rec.phases), "searches": self.rec.searches,
                "ghost_visits": self.rec.ghost_visits, "relocations": self.rec.relocations,
                "relocations_found": self.rec.relocations_found, **self.method.stats()}
        return ep.finish(self.method.name, self.seed, self.level, exploration_steps=explore_steps,
                         wall_s=clock.seconds, failure=failure, method_info=info,
                         timing={**self.method.timing(), "frames": self.env.rendered - frames0,
                                 "render_s": round(self.env.render_s - render0, 3)})

    def _pre_explore(self) -> int:
        """Run (or replay from the cache) the pre-exploration; returns its ego steps."""
        key = None
        if self.cache is not None:
            key = self.cache.key(self.env, self.task, self.seed, self.noise, self.explore_budget)
            hit = self.cache.get(key)
            if hit is not None:
                steps, percepts, ego_map = hit
                for p in percepts:
                    self.method.observe(p, "explore")
                self.ego_map = ego_map
                self.env.advance_clock(steps)
                return steps
        observer = Observer(self.noise, encoder=self.encoder, rng=np.random.default_rng([self.seed, 0]))
        percepts: list[Percept] = []

        def on_frame(obs) -> None:
            p = observer.observe(Frame.from_observation(obs))
            percepts.append(p)
            self.method.observe(p, "explore")
            self._trace("on_frame", obs, p, "explore", None)

        result = FrontierExplorer(max_steps=self.explore_budget).run(self.env, on_frame=on_frame)
        self.ego_map = result.ego_map
        if self.cache is not None:  # the cache keeps its own copy: this map keeps growing in this episode
            self.cache.put(key, result.steps, percepts, result.ego_map, returned=result.returned)
        return result.steps

    def _on_frame(self, obs) -> None:
        """Every execution frame (the ego's and the external agent's ticks): perceive, map, remember. What the
        ego holds is in front of its own camera: its detection is dropped and its pixels do not map obstacles."""
        if obs is None:
            return
        self.obs = obs
        percept = self.observer.observe(Frame.from_observation(obs))
        held = [d for d in percept.detections if self._is_held(d)] if obs.holding else []
        if held:
            keep = tuple(d for d in percept.detections if all(d is not h for h in held))  # by identity: arrays
            percept = dataclasses.replace(percept, detections=keep)
            mask = np.logical_or.reduce([d.mask for d in held])
            obs = dataclasses.replace(obs, depth=np.where(mask, 0.0, obs.depth).astype(obs.depth.dtype))
        self.percept = percept
        self._votes.add(percept)
        self.ego_map.update(obs)
        self.ego_map.mark_free_disc(obs.ego_pose[0], obs.ego_pose[1], 0.2)
        self.method.observe(percept, "manipulate" if self.phase == "manipulation" else "execute")
        if self._watch is not None:
            det = self._visible(*self._watch)
            if det is not None and self._within_reach(det) and (self._sighting is None
                                                                 or det.pixels > self._sighting[0]):
                self._sighting = (det.pixels, tuple(obs.ego_pose))
        self._trace("on_frame", obs, percept, self.phase, self.ego_map)

    def _trace(self, hook: str, *args) -> None:
        if self.tracer is not None:
            getattr(self.tracer, hook)(*args)

    def _is_held(self, det: Detection) -> bool:
        """A detection of the object in the ego's hand: its category (or a look-alike), next to the camera."""
        held = self.held or self._picking
        if held is None or (det.label != held and det.label not in LOOKALIKES.get(held, ())):
            return False
        return float(np.hypot(*(det.centroid[:2] - np.asarray(self.obs.ego_pose[:2])))) <= HELD_RADIUS_M

    def _act(self, action: Action, phase: str) -> dict:
        if self.ep.out_of_steps:
            raise StepLimit
        before = self.ep.steps
        self.phase = phase
        info = self.ep.step(action)[4]
        self._trace("on_step", action, info, phase)
        self.phase = "execute"
        self.rec.phases[phase] += self.ep.steps - before
        return info

    # ---- sub-goals ----------------------------------------------------------------------------------------

    def _execute(self, subgoals: list[SubGoal]) -> str:
        failure = ""
        skip: str | None = None
        for sg in subgoals:
            if skip is not None and sg.verb == "Put" and sg.obj == skip:
                self._trace("on_subgoal", sg, "skipped")
                self.ep.subgoal_done()
                continue
            skip = None
            why = self._subgoal(sg)
            if why:
                failure = failure or f"{sg.describe()}: {why}"
                if sg.verb == "Pick":
                    skip = sg.obj
            self._trace("on_subgoal", sg, why)
            self.ep.subgoal_done()
        return failure

    def _subgoal(self, sg: SubGoal) -> str:
        """Carry out one sub-goal; returns "" or why it failed."""
        if sg.verb == "Pick":
            if self.obs.holding:
                return "hand not empty"
            return self._find_and(sg.obj, "object", "PickupObject", source=sg.source, near=sg.near)
        if sg.verb == "Put":
            if not self.obs.holding:
                return "hand empty"
            kind = "carrier" if CATEGORIES[sg.receptacle].role == "carrier" else "object"
            return self._find_and(sg.receptacle, kind, "PutObject", near=sg.near)
        kind = "carrier" if CATEGORIES[sg.obj].role == "carrier" else "object"
        return self._find_and(sg.obj, kind, f"{sg.verb}Object", near=sg.near)

    def _find_and(self, category: str, kind: str, verb: str, *, source=None, near=None) -> str:
        """Search for ``category`` and apply ``verb`` to it once found."""
        search = self.method.search(category, kind=kind, source=source, near=near)
        why, in_view = "not found", False
        tried: list[tuple[Candidate, bool]] = []
        try:
            for i in range(self.cfg.max_candidates):
                if getattr(search, "look_around", False):  # asked for by its protocol (methods.base.Search)
                    self._look_around()
                cand = search.next()
                if i == 0:  # the target in view and in reach is acted on at once where the method's first place
                    det = self._visible(category)  # agrees (or it names none): with a look-alike or a second
                    if det is not None and self._within_reach(det) and (cand is None or self._holds(cand, det)):
                        why = self._manipulate(verb, category, det)  # instance in view, the memory decides
                        if not why:
                            in_view = True
                            if cand is not None:
                                search.report(cand, True)
                            return ""
                if cand is None:
                    break
                self._trace("on_candidate", category, cand, search)
                found = self._visit(cand, category)
                tried.append((cand, found is not None))
                search.report(cand, found is not None)
                self._count_visit(cand, found is not None)
                if found is None:
                    continue
                why = self._manipulate(verb, category, found)
                if not why:
                    return ""
            return why
        finally:
            entry = {"category": category, "kind": kind, "in_view": in_view, **search.record()}
            self.rec.searches.append(entry)
            self._trace("on_search", category, kind, entry, tried)

    def _look_around(self) -> None:
        """Turn in place through the four headings, back to the first; every view is perceived as always."""
        for _ in range(4):
            self._act(Action("RotateLeft"), "search")

    def _holds(self, cand: Candidate, det: Detection) -> bool:
        """Whether ``det`` is where ``cand`` says, by the visits' rule: in its box widened by verify_radius_m, or
        anywhere for a place to look from."""
        r = self.cfg.verify_radius_m
        return cand.kind == "place" or bool(np.all(det.centroid >= np.asarray(cand.bbox_min) - r)
                                            and np.all(det.centroid <= np.asarray(cand.bbox_max) + r))

    def _count_visit(self, cand: Candidate, found: bool) -> None:
        if cand.kind == "object" and not found:
            self.rec.ghost_visits += 1
        if cand.stage in ("trajectory", "affinity", "explore"):
            self.rec.relocations += 1
            self.rec.relocations_found += int(found)

    # ---- looking ------------------------------------------------------------------------------------------

    def _visit(self, cand: Candidate, category: str) -> Detection | None:
        """Go where ``cand`` can be seen and look; the target's detection in the current frame, or None. Kinds:
        "object" (the target should be in the candidate's box), "carrier" (the target in or on it), "place" (a
        location to look at: the target anywhere in view counts). When the candidate's place is not in view from
        a pose (something in the way; a closed container around it counts as in view), the next pose from another
        side is tried (ControllerConfig.other_side_m), the first two of them from farther (far_bands_m: a table
        top or a low cabinet's top hides what is under it from close by). When no pose shows the target but a
        frame on the way did, within reach, the ego goes back to where it saw it best. Then, for every kind
        alike, from the pose that saw the place or the last one reached: a second tilt at a tall place and a look
        inside what opens there (:meth:`_containers_at`)."""
        phase = "search" if cand.stage in ("trajectory", "affinity", "explore") else "navigation"
        lo, hi = np.asarray(cand.bbox_min, float), np.asarray(cand.bbox_max, float)
        r = self.cfg.verify_radius_m
        anywhere = cand.kind == "place"  # a place to look from: the target anywhere in view
        box = (None, None) if anywhere else (lo - r, hi + r)
        self._watch, self._sighting = (category, *box), None
        try:
            det, arrived = self._view_for(cand, category, lo, hi, box, phase)
            if det is None and self._sighting is not None:  # seen on the way, within reach: go back there
                x, y, heading, horizon = self._sighting[1]
                if self._go((x, y, int(round(heading)) % 360, horizon), phase):
                    arrived = True
                    det = self._visible(category, *box)
        finally:
            self._watch = None
        if det is not None or not arrived:
            return det
        # from the pose that saw the place (or the last one tried: a closed door may be what hides it)
        if hi[2] - lo[2] > self.cfg.tall_m or cand.kind == "object":  # a second tilt: a tall place, or a
            # small thing perception may have missed in this frame (a second frame, another angle)
            h = self.obs.ego_pose[3]
            self._tilt(h + LOOK_STEP_DEG if h < 30 else h - LOOK_STEP_DEG, phase)
            det = self._visible(category, lo - r, hi + r)
            if det is not None:
                return det
        if not self.cfg.open_to_search:
            return None
        for label, c_lo, c_hi in self._containers_at(cand, lo, hi)[: self.cfg.max_open]:
            det = self._look_inside(label, c_lo, c_hi, category)
            if det is not None:
                return det
        return None

    def _view_for(self, cand: Candidate, category: str, lo: np.ndarray, hi: np.ndarray, box: tuple,
                  phase: str) -> tuple[Detection | None, bool]:
        """The view poses of :meth:`_visit` (its docstring): (the target's detection or None, whether a pose was
        reached)."""
        arrived, tries, far = False, 0, list(self.cfg.far_bands_m)
        hidden: list[tuple] = []  # (x, y, heading or None, radius): poses like these do not show the place
        poses = deque(self._view_poses(lo, hi))
        while poses and tries < self.cfg.max_view_tries:
            pose = poses.popleft()
            if self._like_hidden(pose, hidden):  # hidden from a pose like it: look from another side
                continue
            tries += 1
            if not self._go(pose, phase):
                continue
            arrived = True
            if math.hypot(pose[0] - self.obs.ego_pose[0], pose[1] - self.obs.ego_pose[1]) > 0.1:
                hidden.append((pose[0], pose[1], None, self.cfg.other_side_m))  # the map took it for free: it is not
            det = self._visible(category, *box)
            if det is not None:
                return det, True
            if cand.kind == "place" or (self._in_view(lo, hi, cand.label) if cand.kind == "carrier"
                                        else self._sees_point(cand.position) or self._closed_around(cand.position)):
                break
            hidden.append((*self.obs.ego_pose[:2], int(self.obs.ego_pose[2]) % 360, self.cfg.other_side_m))
            while far:  # the next try from farther: the nearest band with a pose unlike the hidden ones
                q = next((q for q in self._view_poses(lo, hi, band=far.pop(0)) if not self._like_hidden(q, hidden)),
                         None)
                if q is not None:
                    poses.appendleft(q)
                    break
        return None, arrived

    @staticmethod
    def _like_hidden(pose, hidden: list[tuple]) -> bool:
        return any((h is None or pose[2] == h) and math.hypot(pose[0] - x, pose[1] - y) < reach
                   for x, y, h, reach in hidden)

    def _containers_at(self, cand: Candidate, lo: np.ndarray,
                       hi: np.ndarray) -> list[tuple[str, np.ndarray, np.ndarray]]:
        """The things that open perceived at the visited place, as (label, box lo, box hi): detections of an
        openable category whose box meets the candidate's box widened by ``verify_radius_m`` (a fridge's door,
        seen, holds the remembered egg behind it though its centroid is a metre above; kitchen_3_v3_t4) and that are
        within reach, the candidate itself first when it is an openable carrier (its remembered box: the one it
        was found by), the others nearest first (their perceived boxes). The same rule for every candidate kind."""
        r = self.cfg.verify_radius_m
        own = CATEGORIES.get(cand.label)
        out = []
        if cand.kind == "carrier" and own is not None and own.openable:
            out.append((cand.label, lo, hi))
        others = [d for d in (self.percept.detections if self.percept is not None else ())
                  if (info := CATEGORIES.get(d.label)) is not None and info.openable
                  and not (out and d.label == cand.label)
                  and np.all(d.points.min(axis=0) <= hi + r) and np.all(d.points.max(axis=0) >= lo - r)
                  and self._within_reach(d)]
        for d in sorted(others, key=lambda d: (d.distance_m, -d.pixels)):
            out.append((d.label, d.points.min(axis=0), d.points.max(axis=0)))
        return out

    def _look_inside(self, label: str, lo: np.ndarray, hi: np.ndarray, category: str) -> Detection | None:
        """Open the ``label`` container in the box lo..hi, look in (from here, tilted down, then from close by
        over its walls) and close it again when the target is not inside; the target's detection or None."""
        r = self.cfg.verify_radius_m
        container = self._visible(label, lo - r, hi + r)
        if container is None:  # from right in front a fridge fills most of the frame, and perception drops masks
            for pose in self._view_poses(lo, hi, band=self.cfg.far_bands_m[0])[:1]:  # over half the image: farther
                if self._go(pose, "search"):
                    container = self._visible(label, lo - r, hi + r)
        if container is None:
            return None
        info = self._act(self._pixel_action("OpenObject", container), "search")
        opened = info["success"]  # an open one (left so by the ego or the human) is looked into all the same
        if not opened and info["reason"] != "already open":
            return None
        det = self._visible(category, lo - r, hi + r)
        if det is None and self.obs.ego_pose[3] < 60:  # look down into it
            self._tilt(self.obs.ego_pose[3] + LOOK_STEP_DEG, "search")
            det = self._visible(category, lo - r, hi + r)
        if det is None:  # and from close by, over its walls
            for pose in self._view_poses(lo, hi, close=True)[:1]:
                if self._go(pose, "search"):
                    self._tilt(min(60.0, pose[3] + LOOK_STEP_DEG), "search")
                    det = self._visible(category, lo - r, hi + r)
        if det is None and self.cfg.step_back:  # and from a step back: from right in front, a cabinet's own
            here = self.obs.ego_pose[:2]  # shelf or door edge hides its lower shelf
            for pose in [q for q in self._view_poses(lo, hi, band=self.cfg.step_back_m)
                         if math.hypot(q[0] - here[0], q[1] - here[1]) > 0.2][:1]:
                if self._go((*pose[:3], 30.0), "search"):
                    det = self._visible(category, lo - r, hi + r)
                    if det is None:
                        self._tilt(60.0, "search")
                        det = self._visible(category, lo - r, hi + r)
        if det is None and opened:
            container = self._visible(label, lo - r, hi + r)
            if container is not None:
                self._act(self._pixel_action("CloseObject", container), "search")
        return det

    def _in_view(self, lo: np.ndarray, hi: np.ndarray, label: str) -> bool:
        """Whether this frame shows a detection of ``label`` (a carrier) in the place lo..hi."""
        r = self.cfg.verify_radius_m
        return any(d.label == label and np.all(d.centroid >= lo - r) and np.all(d.centroid <= hi + r)
                   for d in (self.percept.detections if self.percept is not None else ()))

    def _closed_around(self, p: np.ndarray, margin_m: float = 0.05) -> bool:
        """Whether this frame shows something that opens around the world point ``p`` (a perceived box of an
        openable category holding it): the place is in view, behind a door to open, not hidden."""
        return any((info := CATEGORIES.get(d.label)) is not None and info.openable
                   and np.all(p >= d.points.min(axis=0) - margin_m) and np.all(p <= d.points.max(axis=0) + margin_m)
                   for d in (self.percept.detections if self.percept is not None else ()))

    def _sees_point(self, p: np.ndarray, tol_m: float = 0.15) -> bool:
        """Whether the world point ``p`` is in this frame and not hidden (depth there reaches it)."""
        o = self.obs
        q = np.asarray(o.cam_rot, float).T @ (np.asarray(p, float) - np.asarray(o.cam_pos, float))
        if q[2] >= -1e-6:  # behind the camera (it looks along -z)
            return False
        K = np.asarray(o.intrinsics, float)
        u = int(K[0, 0] * q[0] / -q[2] + K[0, 2])
        v = int(-K[1, 1] * q[1] / -q[2] + K[1, 2])
        h, w = o.depth.shape
        if not (0 <= u < w and 0 <= v < h):
            return False
        d = float(o.depth[v, u])
        return d <= 0 or d >= -q[2] - tol_m

    def _visible(self, category: str, lo=None, hi=None) -> Detection | None:
        """The target's detection in the current percept (inside the box lo..hi when given), the nearest."""
        if self.percept is None:
            return None
        dets = [d for d in self.percept.detections if d.label == category and self._votes.agrees(d)]
        if lo is not None:
            dets = [d for d in dets if np.all(d.centroid >= lo) and np.all(d.centroid <= hi)]
        if not dets:
            return None
        return min(dets, key=lambda d: (d.distance_m, -d.pixels))

    def _within_reach(self, det: Detection) -> bool:
        x, y = self.obs.ego_pose[:2]
        lo, hi = det.points.min(axis=0), det.points.max(axis=0)
        p = np.array([x, y])
        return float(np.hypot(*(p - np.clip(p, lo[:2], hi[:2])))) <= INTERACT_M - 0.1

    def _view_poses(self, lo: np.ndarray, hi: np.ndarray, *, close: bool = False,
                    band: tuple[float, float] | None = None) -> list[tuple[float, float, int, float]]:
        """Standing poses (x, y, heading, horizon) on the ego map from which the box lo..hi is in reach, best
        first: fewest steps from here plus ``far_penalty`` per metre beyond ``view_near_m``. Each faces the
        box's nearest point, the camera tilted at its top (where things rest) for low boxes, its middle else.
        ``close``: only poses within view_near_m (to look into an open container); ``band``: only poses whose
        distance to the box is in [band[0], band[1]] metres. Poses whose line to the box's centre crosses a wall
        the ego has seen (:meth:`EgoMap.walls_between`) are left out while any other is left: from the next room
        a box against the wall between is in reach and out of sight (the fresh-oracle probe on the house set
        found it: house_3r_0_v4_t1, house_3r_2_v4_t1)."""
        grid = self.ego_map.nav_grid(unknown_is_free=True)  # the walk itself is planned by the navigation stack
        x, y, heading, _ = self.obs.ego_pose
        start = grid.cell_of(x, y)
        if not grid.in_bounds(*start):
            return []
        best = step_field(grid, start, HEADINGS.index(int(heading) % 360)).min(axis=2)
        # cells the map cannot connect (a gap in what the ego has seen) stay candidates at a guessed cost: the
        # navigation stack plans the real walk and says when a goal is unreachable
        cells = np.argwhere(grid.free | np.isfinite(best))
        guess = (np.abs(cells[:, 0] - start[0]) + np.abs(cells[:, 1] - start[1])) * 1.5 + 4.0
        best = best.copy()
        best[tuple(cells.T)] = np.where(np.isfinite(best[tuple(cells.T)]), best[tuple(cells.T)], guess)
        pts = np.column_stack([grid.x0 + cells[:, 0] * grid.step_m, grid.y0 + cells[:, 1] * grid.step_m])
        near = np.clip(pts, lo[:2], hi[:2])
        d = np.hypot(*(pts - near).T)
        ok = (d >= (self.cfg.close_min_m if close else self.cfg.view_min_m)) & (d <= (self.cfg.view_near_m if close
                                                                                     else self.cfg.view_max_m))
        if band is not None:
            ok = (d >= band[0]) & (d <= band[1])
        elif not ok.any():  # none that near: any cell in reach, or for a close look the nearest (a box on a bed)
            ok = d <= INTERACT_M - 0.1
            if close:
                ok &= d >= self.cfg.close_min_m
                if ok.any():
                    ok &= d <= d[ok].min() + 0.05
        sel = np.flatnonzero(ok)  # not from behind a wall: in the next room the box is in reach, not in view
        blocked = self.ego_map.walls_between(pts[sel], (lo[:2] + hi[:2]) / 2, lo, hi)
        if not blocked.all():
            ok[sel[blocked]] = False
        near_m = self.cfg.view_min_m if close else self.cfg.view_near_m  # into an open container: as close as can be
        cost = best[tuple(cells[ok].T)] + self.cfg.far_penalty * np.maximum(0.0, d[ok] - near_m)
        pts, near = pts[ok], near[ok]
        z = hi[2] if hi[2] - lo[2] < self.cfg.tall_m else (lo[2] + hi[2]) / 2
        cam_z = float(self.obs.cam_pos[2])
        poses = []
        for k in np.lexsort((pts[:, 1], pts[:, 0], np.round(cost, 6))):
            px, py = pts[k]
            aim = near[k] if np.hypot(*(near[k] - pts[k])) > 1e-6 else (lo[:2] + hi[:2]) / 2
            dx, dy = aim[0] - px, aim[1] - py
            h = int(round(math.degrees(math.atan2(dy, dx)) / 90.0)) % 4 * 90
            pitch = math.degrees(math.atan2(cam_z - z, max(math.hypot(dx, dy), 0.3)))
            horizon = float(np.clip(round(pitch / LOOK_STEP_DEG) * LOOK_STEP_DEG, -30, 60))
            poses.append((float(px), float(py), h, horizon))
        return poses

    def _go(self, pose, phase: str) -> bool:
        """GoToPosition to a pose (nothing when already there)."""
        if self._same_pose(*pose):
            return True
        px, py, h, horizon = pose
        return bool(self._act(Action("GoToPosition", position=(px, py), heading_deg=h, horizon_deg=horizon),
                              phase)["success"])

    def _same_pose(self, x, y, h, horizon) -> bool:
        ex, ey, eh, ehz = self.obs.ego_pose
        return abs(ex - x) < 1e-6 and abs(ey - y) < 1e-6 and int(eh) % 360 == h and abs(ehz - horizon) < 1e-6

    def _tilt(self, horizon: float, phase: str) -> None:
        while abs(self.obs.ego_pose[3] - horizon) > 1e-6:
            if not self._act(Action("LookDown" if horizon > self.obs.ego_pose[3] else "LookUp"), phase)["success"]:
                return

    # ---- acting -------------------------------------------------------------------------------------------

    @staticmethod
    def _pixel_action(name: str, det: Detection) -> Action:
        """Act on a detection through one pixel of its mask: the mask pixel nearest the mask's mean."""
        vs, us = np.nonzero(det.mask)
        k = int(np.argmin((us - us.mean()) ** 2 + (vs - vs.mean()) ** 2))
        return Action(name, pixel=(int(us[k]), int(vs[k])))

    def _manipulate(self, verb: str, category: str, det: Detection) -> str:
        """Apply ``verb`` to the detected target (moving closer first if needed); "" or the failure reason."""
        if not self._within_reach(det):  # closer, to the first pose in reach that still shows it
            lo, hi = det.points.min(axis=0), det.points.max(axis=0)
            arrived, det = False, None
            for pose in self._view_poses(lo, hi)[: self.cfg.max_view_tries]:
                if self._go(pose, "navigation"):
                    arrived = True
                    det = self._visible(category, lo - 0.3, hi + 0.3)
                    if det is not None and self._within_reach(det):
                        break
            if not arrived:
                return "unreachable"
            if det is None:
                return "lost from view"
        self._picking = category if verb == "PickupObject" else None
        info = self._act(self._pixel_action(verb, det), "manipulation")
        self._picking = None
        reason = info["reason"]
        if info["success"]:
            self.held = category if verb == "PickupObject" else (None if verb == "PutObject" else self.held)
        if info["success"] or (verb, reason) in (("OpenObject", "already open"), ("CloseObject", "already closed")):
            return ""
        if verb == "PutObject" and reason == "receptacle closed":
            if self._act(self._pixel_action("OpenObject", det), "manipulation")["success"]:
                det = self._visible(category, det.points.min(axis=0) - 0.3, det.points.max(axis=0) + 0.3) or det
                info = self._act(self._pixel_action(verb, det), "manipulation")
                if info["success"]:
                    self.held = None
                    return ""
                reason = info["reason"]
        return f"{verb} failed: {reason}"


class LabelVotes:
    """Labels of the last ``frames`` percepts by place, against look-alike confusion: a detection labelled L is
    trusted unless, among the detections of L and its look-alikes (``vocabulary.LOOKALIKES``) in the recent frames
    whose centroids lie within ``radius_m`` of it, a look-alike was reported more often than L. One frame's cup
    reported as a mug is outvoted by the frames before it."""

    def __init__(self, frames: int = 12, radius_m: float = 0.12):
        self.radius_m = radius_m
        self._recent: deque = deque(maxlen=frames)

    def add(self, percept: Percept) -> None:
        if percept.detections:
            self._recent.append([(d.centroid, d.label) for d in percept.detections])

    def agrees(self, det: Detection) -> bool:
        rivals = LOOKALIKES.get(det.label, ())
        if not rivals:
            return True
        votes = Counter(label for frame in self._recent for c, label in frame
                        if (label == det.label or label in rivals)
                        and float(np.linalg.norm(c - det.centroid)) <= self.radius_m)
        return votes.get(det.label, 0) >= max(votes.values(), default=0)
