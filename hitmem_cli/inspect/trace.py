"""The per-episode JSON trace: the plan, each sub-goal's searches with their candidates, every ego step.

The episode row summarises; the trace says what happened. ``EpisodeTrace`` is a controller tracer (the hooks of
:class:`Tracer`, see ``agent.controller``) and records

* per sub-goal its outcome and its searches: the row's own entry (``entry``, identical to the row's ``searches``
  item) and each candidate the method proposed, in order: kind, label (the category), stage, position and box
  (metres, world frame), the score fields of ``Candidate.summary`` (S, sim, activeness for objects; P for
  carriers), ``reach_m`` (the ego's closest approach to the box during its visit, xy), ``visited`` (reach_m within
  the 1.5 m interaction reach), ``found``, and for HitMem's relocation the ``sector`` of Eq. 2 at the time of the
  candidate (apex pos_last, unit direction D of Eq. 1, half-angle theta_R / 2, the carriers inside). ``conflict``:
  the first remembered object the ego found absent (the memory-observation conflict that starts relocation);
* per ego step (pre-exploration included, so there are as many as the row's ``steps``): tick, phase, pose (x, y,
  heading, horizon), the low-level action, whether it worked and why not, and the controller's command it was part
  of (a GoToPosition is several steps; pre-exploration steps have none);
* the external agent's sightings by perception (``agent_sightings``: tick, x, y), the input of Eq. 1.

It only reads what the controller hands it, and HitMem's search state through ``methods.retrieval``'s own
functions with the same inputs its relocation used; it changes nothing and reads no simulator state.
"""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np

from ..methods.retrieval import STAGE_EXPLORE, STAGE_TRAJECTORY, HitMemSearch, displacement_vector, sector_mask
from ..sim.actions import INTERACT_M


class Tracer:
    """The controller's observer hooks (``agent.controller``, "tracer"), all no-ops here."""

    def on_frame(self, obs, percept, phase: str, ego_map) -> None:
        """Every perceived frame; phase "explore" (and no ego map) during a live pre-exploration."""

    def on_step(self, action, info: dict, phase: str) -> None:
        """After an ego action of the execution; ``info["frames"]`` are its steps."""

    def on_candidate(self, category: str, candidate, search) -> None:
        """The method proposed ``candidate`` for ``category``; the ego is about to visit it."""

    def on_search(self, category: str, kind: str, entry: dict, tried: list) -> None:
        """A search ended: ``entry`` as in the row's ``searches``, ``tried`` the (candidate, found) pairs."""

    def on_subgoal(self, subgoal, failure: str) -> None:
        """A sub-goal ended: "" when it worked, else why not ("skipped" after a failed Pick)."""


def relocation_sector(search) -> dict[str, Any] | None:
    """The sector HitMem's relocation uses now (Eq. 1 and 2, ``retrieval.relocation_candidates``), or None when
    ``search`` is not a HitMem search in relocation with a direction D (no conflict yet, the agent's trajectory
    gives no direction, or the trajectory stage is switched off)."""
    if not isinstance(search, HitMemSearch) or not search.relocation_started or search.pos_last is None:
        return None
    cfg = search.config
    D = displacement_vector(search.memory, search.pos_last, k=cfg.k_next) if cfg.trajectory else None
    if D is None:
        return None
    carriers = search.memory.carriers()
    inside = (sector_mask(D, search.pos_last, np.stack([c.position for c in carriers]), cfg.theta_R)
              if carriers else np.zeros(0, bool))
    d = np.asarray(D, float) / float(np.linalg.norm(D))
    return {"apex": _round(search.pos_last[:2]), "direction": _round(d, 4),
            "direction_deg": round(math.degrees(math.atan2(d[1], d[0])), 2),
            "half_angle_deg": round(math.degrees(cfg.theta_R / 2), 2),
            "inside": [int(c.id) for c, m in zip(carriers, inside, strict=True) if m]}


def box_distance_xy(xy, lo, hi) -> float:
    """Horizontal distance from a point to a box (0 inside)."""
    p = np.asarray(xy, float)[:2]
    return float(np.hypot(*(p - np.clip(p, np.asarray(lo, float)[:2], np.asarray(hi, float)[:2]))))


def _round(v, nd: int = 3) -> list[float]:
    return [round(float(x), nd) for x in v]


def _pose(obs) -> list[float]:
    x, y, h, horizon = obs.ego_pose
    return [round(float(x), 3), round(float(y), 3), int(h), round(float(horizon), 2)]


class EpisodeTrace(Tracer):
    """Collects one episode's trace (module docstring); ``to_json(result)`` gives it."""

    def __init__(self, task, method: str, *, seed: int, level: str):
        self.task, self.method, self.seed, self.level = task, method, seed, level
        self.steps: list[dict] = []
        self.sightings: list[list[float]] = []
        self.subgoals: list[dict] = []
        self._searches: list[dict] = []  # of the sub-goal under way
        self._candidates: list[dict] = []  # of the search under way
        self._tick: int | None = None  # the latest pre-exploration tick (its first frame is no step)
        self._xy: tuple[float, float] | None = None

    def on_frame(self, obs, percept, phase: str, ego_map) -> None:
        self._xy = obs.ego_pose[:2]
        self.sightings.extend([int(a.tick), *_round(a.position[:2])] for a in percept.agents)
        if phase == "explore":
            if self._tick is not None and obs.tick > self._tick:
                self.steps.append(self._step(obs, "exploration", None))
            self._tick = obs.tick if self._tick is None else max(self._tick, obs.tick)
        if self._candidates and self._candidates[-1]["found"] is None:
            self._approach(self._candidates[-1])

    def on_step(self, action, info: dict, phase: str) -> None:
        self.steps.extend(self._step(f, phase, action.name) for f in info["frames"])

    def on_candidate(self, category: str, candidate, search) -> None:
        sector = relocation_sector(search) if candidate.stage in (STAGE_TRAJECTORY, STAGE_EXPLORE) else None
        c = {**candidate.summary(), "bbox_min": _round(candidate.bbox_min), "bbox_max": _round(candidate.bbox_max),
             "sector": sector, "reach_m": None, "visited": None, "found": None}
        self._approach(c)
        self._candidates.append(c)

    def on_search(self, category: str, kind: str, entry: dict, tried: list) -> None:
        for c, (_, found) in zip(self._candidates, tried, strict=True):
            c["found"] = bool(found)
            c["visited"] = c["reach_m"] is not None and c["reach_m"] <= INTERACT_M
        conflict = next((c for c in self._candidates if c["kind"] == "object" and not c["found"]), None)
        self._searches.append({"entry": json.loads(json.dumps(entry)), "candidates": self._candidates,
                               "conflict": None if conflict is None else {k: conflict[k] for k in (
                                   "node_id", "label", "position", "bbox_min", "bbox_max")}})
        self._candidates = []

    def on_subgoal(self, subgoal, failure: str) -> None:
        self.subgoals.append({"subgoal": subgoal.describe(), "failure": failure, "searches": self._searches})
        self._searches = []

    def _approach(self, c: dict) -> None:
        if self._xy is not None:
            d = round(box_distance_xy(self._xy, c["bbox_min"], c["bbox_max"]), 3)
            c["reach_m"] = d if c["reach_m"] is None else min(c["reach_m"], d)

    @staticmethod
    def _step(obs, phase: str, command: str | None) -> dict:
        return {"tick": int(obs.tick), "phase": phase, "pose": _pose(obs), "action": obs.last_action,
                "success": bool(obs.last_success), "reason": obs.last_reason, "command": command}

    def to_json(self, result, **extra: Any) -> dict[str, Any]:
        """The trace of the finished episode (``result``: its EpisodeResult), with ``extra`` keys (the video)."""
        info = result.method_info
        subgoals = list(self.subgoals)
        if self._searches:  # the step limit cut a sub-goal short: name it from the plan
            plan = info.get("plan") or []
            name = plan[len(subgoals)] if len(subgoals) < len(plan) else "?"
            subgoals.append({"subgoal": name, "failure": result.failure, "searches": self._searches})
        return {
            "task": self.task.id, "scene": self.task.scene, "method": self.method, "seed": self.seed,
            "level": self.level, "instruction": getattr(self.task.instructions, self.level),
            "planner": info.get("planner"), "plan": info.get("plan", []), "repairs": info.get("repairs", []),
            "result": {k: getattr(result, k) for k in ("success", "steps", "exploration_steps", "goal_met",
                                                       "goal_total", "spl", "failure", "error")},
            "subgoals": subgoals, "steps": self.steps, "agent_sightings": self.sightings, **extra,
        }
