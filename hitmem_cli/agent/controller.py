"""The episode controller: the ego's body for every memory method (DESIGN.md, "One episode, end to end").

For one task it runs, in order:

1. Pre-exploration, identical for every method: :class:`~hitmem_cli.explore.FrontierExplorer` from the task's
   start pose and back; every frame goes through perception into the method (phase "explore"). Its steps count.
   The exploration and its percepts are cached in-process per (scene, start poses, seed, perception noise), so
   a second method on the same episode replays the same frames (:mod:`hitmem_cli.agent.cache`).
2. Execution starts (the external agent's ``before_start`` bursts fire); from now on every tick's frame, the
   human's included, is perceived and handed to the method (phase "execute", or "manipulate" for the frame that
   follows an object action).
3. The planner turns the instruction into sub-goals; the plan checker repairs what it can.
4. Each sub-goal: ask the method where the target is (``MemoryMethod.search``), walk to a pose that views each
   candidate (``GoToPosition`` on the ego's own map from pre-exploration), look, verify by perception (a detection
   with the target's label near the candidate), report to the method, and act on the target by a pixel of its
   mask. At a carrier candidate the ego scans it (a second camera tilt for tall ones) and opens it when it opens
   (closing it again when the target is not inside). A Pick that fails skips the Put of the same object; the rest
   of the plan goes on.
5. ``Done`` and the verdict (ground truth, in ``bench.episode``), with the per-episode records: steps by phase
   (exploration, navigation, search, manipulation), relocation attempts and whether they found the target,
   visits to ghost entries (memory said the target was there and it was not), the planner's accuracy against the
   gold sub-goals, the failure reason.

The controller reads only observations (images, intrinsics, camera pose, its own pose, whether its action worked)
and perception output; it never calls the simulator with an object id.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..bench.episode import MAX_EGO_STEPS, Episode, EpisodeResult, Stopwatch
from ..bench.spec import TaskSpec
from ..explore import EgoMap, FrontierExplorer, step_field
from ..methods.base import MemoryMethod
from ..methods.retrieval import Candidate
from ..perception import Frame, NoiseConfig, Observer, get_encoder
from ..perception.types import Detection, Percept
from ..planning import PlannerError, accuracy, check_plan
from ..planning.types import SubGoal
from ..sim.actions import INTERACT_M, LOOK_STEP_DEG, Action
from ..vocabulary import CATEGORIES
from .cache import ExplorationCache

HEADINGS = (0, 90, 180, 270)


@dataclass(frozen=True)
class ControllerConfig:
    """Knobs of the ego's body (shared by every method).

    view_min_m / view_max_m: the ego stands this far (horizontal, to the target's box) from what it looks at;
    view_max_m stays inside the 1.5 m reach; standing cells cost their steps plus far_penalty per metre beyond
    view_near_m. verify_radius_m: a detection of the target counts as "there" when its
    centroid is this close to the candidate's box. max_view_tries: standing cells tried per candidate when a
    GoToPosition fails. explore_max_steps: the pre-exploration budget. tall_m: carriers taller than this get a
    second look at another camera tilt. open_to_search: open closed carriers that open when searching them.
    """

    view_min_m: float = 0.25
    view_max_m: float = 1.2
    view_near_m: float = 0.6
    far_penalty: float = 8.0  # steps per metre beyond view_near_m
    verify_radius_m: float = 0.5
    max_view_tries: int = 3
    explore_max_steps: int = 200
    tall_m: float = 0.9
    open_to_search: bool = True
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
    """The 500-step budget is spent."""


class Controller:
    """Runs one episode of ``method`` on ``task`` (see the module docstring)."""

    def __init__(self, env, task: TaskSpec, method: MemoryMethod, planner, *, seed: int = 0, level: str = "clear",
                 noise: NoiseConfig | None = None, config: ControllerConfig = ControllerConfig(),  # noqa: B008
                 cache: ExplorationCache | None = None, max_steps: int = MAX_EGO_STEPS):
        self.env, self.task, self.method, self.planner = env, task, method, planner
        self.seed, self.level, self.cfg = seed, level, config
        self.noise = noise if noise is not None else NoiseConfig.default()
        self.cache = cache
        self.max_steps = max_steps
        self.encoder = get_encoder()
        self.rec = _Records()
        self.phase = "execute"
        self.percept: Percept | None = None
        self.obs = None
        self.ego_map: EgoMap | None = None
        self._cat_text = {}

    # ---- the episode ---------------------------------------------------------------------------------------

    def run(self) -> EpisodeResult:
        clock = Stopwatch()
        ep = self.ep = Episode(self.env, self.task, start=False, on_frame=self._on_frame, max_steps=self.max_steps)
        self.obs = ep.obs
        explore_steps = self._pre_explore()
        self.rec.phases["exploration"] = explore_steps
        self.observer = Observer(self.noise, encoder=self.encoder, rng=np.random.default_rng([self.seed, 1]))
        self._on_frame(self.env.last_observation)
        ep.start()
        failure, plan_info = "", {}
        instruction = getattr(self.task.instructions, self.level)
        try:
            plan = self.planner.plan(instruction, task=self.task)
            subgoals, repairs = check_plan(plan.subgoals)
            acc = accuracy(plan.subgoals, self.task.subgoals)
            plan_info = {"planner": plan.planner, "plan": [s.describe() for s in subgoals], "repairs": repairs,
                         "plan_exact": acc["exact"], "plan_subgoal_acc": round(acc["subgoal_acc"], 4),
                         "planner_error": plan.error}
        except PlannerError as e:
            subgoals, plan_info = [], {"planner_error": str(e), "plan_exact": False, "plan_subgoal_acc": 0.0}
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
                         wall_s=clock.seconds, failure=failure, method_info=info, timing=self.method.timing())

    def _pre_explore(self) -> int:
        """Run (or replay from the cache) the pre-exploration; returns its ego steps."""
        key = None
        if self.cache is not None:
            key = self.cache.key(self.env, self.task, self.seed, self.noise)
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

        result = FrontierExplorer(max_steps=self.cfg.explore_max_steps).run(self.env, on_frame=on_frame)
        self.ego_map = result.ego_map
        if self.cache is not None:  # the cache keeps its own copy: this map keeps growing in this episode
            self.cache.put(key, result.steps, percepts, result.ego_map, returned=result.returned)
        return result.steps

    def _on_frame(self, obs) -> None:
        """Every execution frame (the ego's and the external agent's ticks): perceive, map, remember."""
        if obs is None:
            return
        self.obs = obs
        self.percept = self.observer.observe(Frame.from_observation(obs))
        self.ego_map.update(obs)
        self.ego_map.mark_free_disc(obs.ego_pose[0], obs.ego_pose[1], 0.2)
        self.method.observe(self.percept, "manipulate" if self.phase == "manipulation" else "execute")

    def _act(self, action: Action, phase: str) -> dict:
        if self.ep.out_of_steps:
            raise StepLimit
        before = self.ep.steps
        self.phase = phase
        info = self.ep.step(action)[4]
        self.phase = "execute"
        self.rec.phases[phase] += self.ep.steps - before
        return info

    # ---- sub-goals ----------------------------------------------------------------------------------------

    def _execute(self, subgoals: list[SubGoal]) -> str:
        failure = ""
        skip: str | None = None
        for sg in subgoals:
            if skip is not None and sg.verb == "Put" and sg.obj == skip:
                self.ep.subgoal_done()
                continue
            skip = None
            why = self._subgoal(sg)
            if why:
                failure = failure or f"{sg.describe()}: {why}"
                if sg.verb == "Pick":
                    skip = sg.obj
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
        try:
            det = self._visible(category)
            if det is not None and self._within_reach(det):
                why = self._manipulate(verb, category, det)
                if not why:
                    in_view = True
                    return ""
            for _ in range(self.cfg.max_candidates):
                cand = search.next()
                if cand is None:
                    break
                found = self._visit(cand, category)
                search.report(cand, found is not None)
                self._count_visit(cand, found is not None)
                if found is None:
                    continue
                why = self._manipulate(verb, category, found)
                if not why:
                    return ""
            return why
        finally:
            self.rec.searches.append({"category": category, "kind": kind, "in_view": in_view, **search.record()})

    def _count_visit(self, cand: Candidate, found: bool) -> None:
        if cand.kind == "object" and not found:
            self.rec.ghost_visits += 1
        if cand.stage in ("trajectory", "affinity", "explore"):
            self.rec.relocations += 1
            self.rec.relocations_found += int(found)

    # ---- looking ------------------------------------------------------------------------------------------

    def _visit(self, cand: Candidate, category: str) -> Detection | None:
        """Go where ``cand`` can be seen and look; the target's detection in the current frame, or None."""
        phase = "search" if cand.stage in ("trajectory", "affinity", "explore") else "navigation"
        lo, hi = np.asarray(cand.bbox_min, float), np.asarray(cand.bbox_max, float)
        if not self._view(lo, hi, phase):
            return None
        radius = self.cfg.verify_radius_m
        det = self._visible(category, lo - radius, hi + radius)
        if det is not None or cand.kind != "carrier":
            return det
        # a carrier: a second tilt for tall ones, and a look inside the ones that open
        if hi[2] - lo[2] > self.cfg.tall_m:
            h = self.obs.ego_pose[3]
            other = h + LOOK_STEP_DEG if h < 30 else h - LOOK_STEP_DEG
            self._tilt(other, phase)
            det = self._visible(category, lo - radius, hi + radius)
            if det is not None:
                return det
        info = CATEGORIES.get(cand.label)
        if self.cfg.open_to_search and info is not None and info.openable:
            carrier = self._visible(cand.label, lo - radius, hi + radius)
            if carrier is not None and self._act(self._pixel_action("OpenObject", carrier), "search")["success"]:
                det = self._visible(category, lo - radius, hi + radius)
                if det is None and self.obs.ego_pose[3] < 60:  # look down into it
                    self._tilt(self.obs.ego_pose[3] + LOOK_STEP_DEG, "search")
                    det = self._visible(category, lo - radius, hi + radius)
                if det is None:
                    carrier = self._visible(cand.label, lo - radius, hi + radius)
                    if carrier is not None:
                        self._act(self._pixel_action("CloseObject", carrier), "search")
                return det
        return None

    def _visible(self, category: str, lo=None, hi=None) -> Detection | None:
        """The target's detection in the current percept (inside the box lo..hi when given), the nearest."""
        if self.percept is None:
            return None
        dets = [d for d in self.percept.detections if d.label == category]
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

    def _view(self, lo: np.ndarray, hi: np.ndarray, phase: str) -> bool:
        """Walk to a free cell of the ego map from which the box lo..hi is in reach and face it."""
        grid = self.ego_map.nav_grid()
        x, y, heading, _ = self.obs.ego_pose
        start = grid.cell_of(x, y)
        dist = step_field(grid, start, HEADINGS.index(int(heading) % 360))
        best = dist.min(axis=2)
        cells = np.argwhere(np.isfinite(best))
        if len(cells) == 0:
            return False
        pts = np.column_stack([grid.x0 + cells[:, 0] * grid.step_m, grid.y0 + cells[:, 1] * grid.step_m])
        near = np.clip(pts, lo[:2], hi[:2])
        d = np.hypot(*(pts - near).T)
        ok = (d >= self.cfg.view_min_m) & (d <= self.cfg.view_max_m)
        if not ok.any():
            ok = d <= INTERACT_M - 0.1
        if not ok.any():
            return False
        # fewest steps, with a penalty for standing further than view_near_m (small things and the inside of a
        # container are seen better from close by)
        cost = best[tuple(cells[ok].T)] + self.cfg.far_penalty * np.maximum(0.0, d[ok] - self.cfg.view_near_m)
        order = np.lexsort((pts[ok, 1], pts[ok, 0], np.round(cost, 6)))
        target = (lo + hi) / 2
        cam_z = float(self.obs.cam_pos[2])
        for k in order[: self.cfg.max_view_tries]:
            px, py = pts[ok][k]
            dx, dy = target[0] - px, target[1] - py
            h = int(round(math.degrees(math.atan2(dy, dx)) / 90.0)) % 4 * 90
            pitch = math.degrees(math.atan2(cam_z - target[2], max(math.hypot(dx, dy), 1e-6)))
            horizon = float(np.clip(round(pitch / LOOK_STEP_DEG) * LOOK_STEP_DEG, -30, 60))
            if self._same_pose(px, py, h, horizon):
                return True
            info = self._act(Action("GoToPosition", position=(float(px), float(py)), heading_deg=h,
                                    horizon_deg=horizon), phase)
            if info["success"]:
                return True
        return False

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
        if not self._within_reach(det):
            lo, hi = det.points.min(axis=0), det.points.max(axis=0)
            if not self._view(lo, hi, "navigation"):
                return "unreachable"
            det = self._visible(category, lo - 0.3, hi + 0.3)
            if det is None:
                return "lost from view"
        info = self._act(self._pixel_action(verb, det), "manipulation")
        reason = info["reason"]
        if info["success"] or (verb, reason) in (("OpenObject", "already open"), ("CloseObject", "already closed")):
            return ""
        if verb == "PutObject" and reason == "receptacle closed":
            if self._act(self._pixel_action("OpenObject", det), "manipulation")["success"]:
                det = self._visible(category, det.points.min(axis=0) - 0.3, det.points.max(axis=0) + 0.3) or det
                info = self._act(self._pixel_action(verb, det), "manipulation")
                if info["success"]:
                    return ""
                reason = info["reason"]
        return f"{verb} failed: {reason}"
