"""Probe agents: what a task set demands, measured without any memory method.

A benchmark's properties are proved by agents that may read ground truth and say so, as the expert does; never by
how a method scores. Three probes, registered as methods of ``hitmem run`` (beside ``expert``; not in ``--method
all``) and run together by ``hitmem tasks probe``:

- ``nothing``: says Done at once. A success means the task is solved without the ego (the human's own placement
  met the goal).
- ``stale-oracle``: perfect knowledge of the world as it was when pre-exploration ended, never updated. For each
  sub-goal it names the target's remembered place, then the remembered places of the other instances of its
  category (nearest to the remembered target first); the shared body goes there, looks, verifies by perception
  and acts. It succeeds only where the displacement does not matter (or the body happens to see the target on the
  way), so its SR is what a memory that never updates gets for free.
- ``fresh-oracle``: knows where every object is now, at every step, and names that place, read again before every
  visit (an object the human carries off while the ego walks to it is followed). It measures whether
  the body (its view poses, its perception with the given noise, its opening of containers) can see and reach
  what the task asks for: its failures are the body's, not memory's.

The oracles are memory methods in every other respect: the same controller (``agent.Controller``) drives them
through the same pre-exploration, perception, verification and manipulation, with the oracle planner (the task's
gold sub-goals). They read the simulator's world (``env.world``, ``env.rules``): that is the point of a probe,
and why this module is in the benchmark package and not in ``hitmem_cli.methods``.
"""

from __future__ import annotations

from collections import deque
from typing import Any

import numpy as np

from ..methods.base import MemoryMethod, Search
from ..methods.retrieval import Candidate
from ..sim.actions import Action
from ..sim.env import DynaEnv
from .episode import Episode, EpisodeResult, Stopwatch
from .spec import TaskSpec

PROBES = ("nothing", "stale-oracle", "fresh-oracle")

Box = tuple[str, np.ndarray, np.ndarray, str]  # category, box lo, box hi, parent id ("" when none)


def world_boxes(env: DynaEnv) -> dict[str, Box]:
    """Every carrier and carried object of the world now: category, world AABB and what it is on or in."""
    w = env.world
    return {e.id: (e.category, *env.rules.object_aabb(e.id), w.parent.get(e.id, ""))
            for e in w.catalog.entries.values() if e.role in ("carrier", "carried")}


class _Places(Search):
    """Places visited in order until the target is found there. ``places()`` lists them: called once (the stale
    oracle's fixed list) or, with ``live``, again at every ``next()`` (the fresh oracle knows where things are now,
    at every step: an object the human carries off while the ego walks to it is followed), skipping the places
    already named (same object, same box)."""

    def __init__(self, places, *, live: bool = False):
        self._places, self._live = places, live
        self._todo = deque(() if live else places())
        self._visited: set[tuple] = set()
        self._attempts: list[dict] = []
        self._found = False

    def next(self) -> Candidate | None:
        if self._found and not self._live:  # found, and acted on unless it was taken meanwhile: then followed
            return None
        if self._live:
            self._todo = deque(c for c in self._places() if self._key(c) not in self._visited)
        if not self._todo:
            return None
        c = self._todo.popleft()
        self._visited.add(self._key(c))
        return c

    @staticmethod
    def _key(c: Candidate) -> tuple:
        return c.node_id, c.kind, *np.round(np.concatenate([c.bbox_min, c.bbox_max]), 2)

    def report(self, candidate: Candidate, found: bool) -> None:
        self._attempts.append(candidate.attempt(found))
        if found:
            self._found = True
            self._todo.clear()

    def record(self) -> dict[str, Any]:
        return {"attempts": self._attempts, "found": self._found, "relocation_started": False,
                "relocation_found": False}


class OracleMemory(MemoryMethod):
    """A memory of ground truth: the world now (``stale=False``) or as it was when pre-exploration ended
    (``stale=True``: the first frame of any later phase takes the snapshot, before execution starts)."""

    def __init__(self, env: DynaEnv, task: TaskSpec, *, stale: bool):
        self.env, self.task, self.stale = env, task, stale
        self.name = "stale-oracle" if stale else "fresh-oracle"
        self._snapshot: dict[str, Box] | None = None
        self._index = env.scene.catalog.index

    def observe(self, percept, phase: str) -> None:
        if self.stale and self._snapshot is None and phase != "explore":
            self._snapshot = world_boxes(self.env)

    def _boxes(self) -> dict[str, Box]:
        if self.stale:
            if self._snapshot is None:
                self._snapshot = world_boxes(self.env)
            return self._snapshot
        return world_boxes(self.env)

    def search(self, category: str, *, kind: str = "object", source: str | None = None,
               near: str | None = None) -> Search:
        return _Places(lambda: self._places(category, kind), live=not self.stale)

    def _places(self, category: str, kind: str) -> list[Candidate]:
        """The target's place, then the other instances of its category (nearest first), each followed by what it
        is on or in, innermost first."""
        boxes = self._boxes()
        target = self.task.targets.get(category)
        same = [oid for oid, b in boxes.items() if b[0] == category and oid != target]
        if target in boxes:
            c = (boxes[target][1] + boxes[target][2]) / 2
            same.sort(key=lambda oid: (float(np.linalg.norm((boxes[oid][1] + boxes[oid][2]) / 2 - c)), oid))
            same.insert(0, target)
        out: list[Candidate] = []
        for oid in same:
            cat, lo, hi, parent = boxes[oid]
            role = "carrier" if kind == "carrier" else "object"
            out.append(self._candidate(oid, cat, lo, hi, role))
            while role == "object" and parent in boxes:  # then what it is on or in, innermost first: the body
                pc, plo, phi, up = boxes[parent]  # scans each and opens the one that opens
                out.append(self._candidate(parent, pc, plo, phi, "carrier"))
                parent = up
        return out

    def _candidate(self, oid: str, category: str, lo, hi, kind: str) -> Candidate:
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        return Candidate(kind, int(self._index[oid]), category, (lo + hi) / 2, lo, hi, 1.0, "semantic")

    def stats(self) -> dict[str, Any]:
        return {"probe": self.name}


def _oracle_episode(env: DynaEnv, task: TaskSpec, *, stale: bool, seed: int, level: str, noise: str = "default",
                    **options) -> EpisodeResult:
    from ..agent import run_episode
    from ..planning.oracle import OraclePlanner

    del options  # the probe's protocol is fixed: gold sub-goals, the body's defaults
    return run_episode(lambda encoder, params: OracleMemory(env, task, stale=stale), env, task, seed=seed,
                       level=level, planner=OraclePlanner(), noise=noise)


def run_stale(env: DynaEnv, task: TaskSpec, *, seed: int = 0, level: str = "clear", **options) -> EpisodeResult:
    """The ``stale-oracle`` probe (module docstring)."""
    return _oracle_episode(env, task, stale=True, seed=seed, level=level, **options)


def run_fresh(env: DynaEnv, task: TaskSpec, *, seed: int = 0, level: str = "clear", **options) -> EpisodeResult:
    """The ``fresh-oracle`` probe (module docstring)."""
    return _oracle_episode(env, task, stale=False, seed=seed, level=level, **options)


def run_nothing(env: DynaEnv, task: TaskSpec, *, seed: int = 0, level: str = "clear", **options) -> EpisodeResult:
    """The ``nothing`` probe: execution starts (``before_start`` bursts fire) and the ego says Done."""
    del options
    clock = Stopwatch()
    ep = Episode(env, task)
    ep.step(Action("Done"))
    return ep.finish("nothing", seed, level, wall_s=clock.seconds, failure="did nothing")


# ---- can the body see it at all? --------------------------------------------------------------------------------


def best_view_px(env: DynaEnv, obj_id: str, horizons=(0.0, 30.0, 60.0)) -> int:
    """The most pixels ``obj_id`` shows in the ego camera from any standing cell the ego can reach within
    GoToObject's distance of it, facing it, at each camera tilt, with the closed containers around it opened
    (ground truth; the world is put back as it was). Below the perception's ``min_pixels`` (25), no body that
    stands and looks can detect it there."""
    w, rules, grid = env.world, env.rules, env.scene.grid
    opened = []
    while (c := w.enclosing_closed(obj_id)) is not None:
        w.set_open(c, True)
        opened.append(c)
    ego = w.agents["ego"]
    cell0, heading0, horizon0 = ego.cell, ego.heading, ego.horizon
    human = w.agents["human"].cell
    index = env.scene.catalog.index[obj_id]
    best = 0
    for c in rules.near_cells(obj_id, sorted(grid.reachable(cell0, {human}))):
        w.set_agent("ego", c, rules.facing(c, obj_id)[0])
        for horizon in horizons:
            w.set_horizon(horizon)
            best = max(best, int(np.count_nonzero(env.peek_seg() == index)))
    w.set_agent("ego", cell0, heading0)
    w.set_horizon(horizon0)
    for c in reversed(opened):
        w.set_open(c, False)
    return best


def target_views(env: DynaEnv, task: TaskSpec) -> dict[str, int]:
    """:func:`best_view_px` of every object the task picks up, measured where it is when the expert (replaying
    its committed demonstration) is about to pick it up: after the human's moves that come before."""
    ep = Episode(env, task)
    views: dict[str, int] = {}
    for block in task.expert:
        for name, oid in block:
            if name == "PickupObject" and oid not in views:
                views[oid] = best_view_px(env, oid)
            action = Action(name) if name in ("LookUp", "LookDown") else Action(name, object_id=oid)
            ep.step(action, privileged=True)
        ep.subgoal_done()
    return views


# ---- hitmem tasks probe: the task set's properties, from the probes' rows ------------------------------------

# what a task set that measures memory under displacement should show (the Dyna v2 targets; DESIGN.md)
TARGETS = {
    "nothing_sr": ("nothing SR", "==", 0.0),
    "stale_sr": ("stale-oracle SR", "<=", 15.0),
    "fresh_sr": ("fresh-oracle SR", ">=", 95.0),
    "unseen_from_source": ("moves the old place's view cannot see, % of moves", ">=", 50.0),
    "put_unseen": ("of those, puts the ego did not see, %", ">=", 50.0),
    "distractor_tasks": ("tasks with a same-category or look-alike distractor, %", ">=", 25.0),
    "near_original_ok": ("near_original moves to other furniture within 1.5 m, %", "==", 100.0),
    "subgoals_ok": ("tasks with 3-5 sub-goals, %", "==", 100.0),
    "expert_median": ("expert steps, median", ">=", 40.0),
    "explore_median": ("pre-exploration steps, median (rooms)", "<=", 45.0),
    "schema_used": ("displacement kinds and triggers of the schema used, %", "==", 100.0),
}
SCHEMA = ("other_carrier", "near_original", "closed_receptacle", "moved_receptacle", "other_room",
          "before_start", "after_subgoal", "at_step")
NEAR_M = 1.5


def _met(op: str, value: float | None, bound: float) -> bool | None:
    if value is None:
        return None
    return {"==": abs(value - bound) < 1e-9, "<=": value <= bound + 1e-9, ">=": value >= bound - 1e-9}[op]


def _top(scene, oid: str) -> str:
    """The furniture an object is on or in at the scene's start (itself for furniture)."""
    while oid in scene.parents:
        oid = scene.parents[oid]
    return oid


def _rates(rows: list[dict]) -> dict[str, Any]:
    """SR and GCR (summed, as the tables) of a probe's rows, in percent (None without rows), and their count."""
    gcr = 100.0 * sum(r["goal_met"] for r in rows) / max(1, sum(r["goal_total"] for r in rows))
    return {"sr": _pct(r["success"] for r in rows), "gcr": round(gcr, 2) if rows else None, "episodes": len(rows)}


def _pct(xs) -> float | None:
    xs = list(xs)
    return round(100.0 * sum(bool(x) for x in xs) / len(xs), 2) if xs else None


def summarize(tasks: list[TaskSpec], rows: dict[str, list[dict]], scenes: dict,
              views: dict[str, dict[str, int]] | None = None) -> dict:
    """Per task and overall: each probe's SR / GCR over its seeds, each burst's properties (from the stale
    oracle's seed-0 row: where the ego stands when a burst fires is the body's, as for every method that walks to
    remembered places), and the targets of :data:`TARGETS` with the measured value and whether each is met.
    ``rows``: probe name -> rows; ``scenes``: scene name -> compiled Scene (for distractors and floor areas);
    ``views``: task id -> :func:`target_views`, which explains the fresh oracle's failures (a target that no pose
    shows with ``min_pixels`` is not perceivable: the task's, not the body's)."""
    from ..perception import NoiseConfig
    from ..vocabulary import LOOKALIKES

    min_px = NoiseConfig.default().min_pixels

    by = {p: {} for p in rows}
    for p, rs in rows.items():
        for r in rs:
            by[p].setdefault(r["task"], []).append(r)
    per_task, bursts_all = [], []
    for t in tasks:
        scene = scenes[t.scene]
        cats = [e.category for e in scene.catalog.entries.values()]
        entry: dict[str, Any] = {"task": t.id, "scene": t.scene, "rooms": scene.spec.room_count,
                                 "subgoals": len(t.subgoals), "expert_steps": t.expert_steps}
        for p, rs in by.items():
            mine = rs.get(t.id, [])
            entry[p] = {**_rates(mine), "failures": sorted({r["failure"] for r in mine if not r["success"]})}
        ref = sorted(by.get("stale-oracle", {}).get(t.id, []), key=lambda r: r["seed"])
        explore = [r["exploration_steps"] for r in ref]
        entry["exploration_steps"] = explore[0] if explore else None
        entry["floor_m2"] = round(len(scene.grid.free_cells()) * scene.grid.step_m ** 2, 2)
        entry["distractor"] = any(cats.count(sg[1]) > 1 or any(a in cats for a in LOOKALIKES.get(sg[1], ()))
                                  for sg in t.subgoals if sg[0] == "Pick")
        entry["views"] = (views or {}).get(t.id)
        entry["unperceivable"] = sorted(o for o, px in (entry["views"] or {}).items() if px < min_px)
        entry["bursts"] = []
        for b in (ref[0]["bursts"] if ref else []):
            cat = scene.catalog[b["object"]].category
            rec = {k: b.get(k) for k in ("kind", "object", "trigger", "ok", "source", "dest", "moved_m",
                                         "other_room", "seen_from_source", "put_seen")}
            rec["human_seen"] = b.get("seen_ticks", 0) > 0  # the ego saw the human during the burst
            rec["distractor"] = cats.count(cat) > 1 or any(a in cats for a in LOOKALIKES.get(cat, ()))
            rec["same_furniture"] = bool(b.get("dest")) and _top(scene, b["dest"]) == _top(scene, b.get("source") or "")
            entry["bursts"].append(rec)
            bursts_all.append(rec)
        per_task.append(entry)
    return {"tasks": per_task, "overall": _overall(per_task, bursts_all, rows)}


def _overall(per_task: list[dict], bursts: list[dict], rows: dict[str, list[dict]]) -> dict:
    out: dict[str, Any] = {}
    for p, rs in rows.items():
        out[p] = _rates(rs)
    moves = [b for b in bursts if b["ok"]]
    unseen = [b for b in moves if not b["seen_from_source"]]
    near = [b for b in moves if b["kind"] == "near_original"]
    rooms1 = [t["exploration_steps"] for t in per_task if t["rooms"] == 1 and t["exploration_steps"] is not None]
    per_m2 = [t["exploration_steps"] / t["floor_m2"] for t in per_task
              if t["exploration_steps"] is not None and t["floor_m2"]]
    experts = [t["expert_steps"] for t in per_task if t["expert_steps"]]
    measured = {
        "nothing_sr": out.get("nothing", {}).get("sr"),
        "stale_sr": out.get("stale-oracle", {}).get("sr"),
        "fresh_sr": out.get("fresh-oracle", {}).get("sr"),
        "unseen_from_source": _pct(not b["seen_from_source"] for b in moves),
        "put_unseen": _pct(not b["put_seen"] for b in unseen),
        "distractor_tasks": _pct(t["distractor"] for t in per_task),
        "near_original_ok": _pct((b["moved_m"] or 0) <= NEAR_M and not b["same_furniture"] for b in near),
        "subgoals_ok": _pct(3 <= t["subgoals"] <= 5 for t in per_task),
        "expert_median": float(np.median(experts)) if experts else None,
        "explore_median": float(np.median(rooms1)) if rooms1 else None,
        "schema_used": _pct(x in {b["kind"] for b in moves} | {b["trigger"].split(":")[0] for b in moves}
                            for x in SCHEMA) if moves else None,
    }
    out["targets"] = {k: {"what": what, "op": op, "bound": bound, "value": measured[k],
                          "met": _met(op, measured[k], bound)} for k, (what, op, bound) in TARGETS.items()}
    fresh_failed = [t for t in per_task if (t.get("fresh-oracle") or {}).get("sr") not in (None, 100.0)]
    out["fresh_failures"] = len(fresh_failed)
    out["fresh_failures_unperceivable"] = sum(bool(t["unperceivable"]) for t in fresh_failed)
    out["moves"] = len(moves)
    out["failed_bursts"] = len(bursts) - len(moves)
    out["other_room_moves"] = sum(bool(b["other_room"]) for b in moves)
    # of those, the ones the ego saw any of (the human carrying it, through a doorway, or the put): the rest it
    # never saw at all
    out["other_room_moves_seen"] = sum(bool(b["other_room"]) and (b.get("human_seen") or b["put_seen"])
                                       for b in moves)
    out["explore_steps_per_m2_median"] = round(float(np.median(per_m2)), 3) if per_m2 else None
    # the stale oracle's SR per displacement kind (a task counts under each kind it has): what a memory that never
    # updates gets for free, kind by kind (near_original moves that the body's look at the old place finds)
    kinds: dict[str, list[float]] = {}
    for t in per_task:
        sr = (t.get("stale-oracle") or {}).get("sr")
        for k in {b["kind"] for b in t["bursts"]} if sr is not None else ():
            kinds.setdefault(k, []).append(sr)
    out["stale_sr_by_kind"] = {k: {"sr": round(float(np.mean(v)), 2), "tasks": len(v)}
                               for k, v in sorted(kinds.items())}
    return out


def format_summary(summary: dict) -> list[str]:
    """The summary as text: a line per task, a line per burst, then the targets."""
    probes = [p for p in PROBES if p in summary["overall"]]
    head = f"{'task':<24}{'sub':>4}{'expert':>7}{'explore':>8}" + "".join(f"{p:>14}" for p in probes) + "  distractor"
    lines = [head]
    for t in summary["tasks"]:
        cells = "".join(f"{_fmt(t[p]['sr']):>14}" for p in probes)
        lines.append(f"{t['task']:<24}{t['subgoals']:>4}{t['expert_steps'] or '-':>7}"
                     f"{t['exploration_steps'] if t['exploration_steps'] is not None else '-':>8}{cells}"
                     f"  {'yes' if t['distractor'] else 'no'}")
        fresh = t.get("fresh-oracle") or {}
        if fresh.get("sr") not in (None, 100.0):
            why = ", ".join(fresh["failures"])
            if t["views"] is None:
                lines.append(f"    fresh-oracle failed ({why})")
            elif t["unperceivable"]:
                px = ", ".join(f"{o} {t['views'][o]} px" for o in t["unperceivable"])
                lines.append(f"    fresh-oracle failed ({why}): not perceivable, at most {px} from any pose")
            else:
                lines.append(f"    fresh-oracle failed ({why}): every target perceivable "
                             f"({', '.join(f'{o} {px} px' for o, px in t['views'].items())}): the body's failure")
        for b in t["bursts"]:
            flags = [f"{b['moved_m']:.2f} m" if b["moved_m"] is not None else "? m",
                     "other room" if b["other_room"] else "",
                     "visible from the old place" if b["seen_from_source"] else "out of sight of the old place",
                     "put seen" if b["put_seen"] else "put unseen",
                     "same furniture" if b["same_furniture"] else "",
                     "distractor" if b["distractor"] else "", "" if b["ok"] else "FAILED"]
            lines.append(f"    {b['kind']} {b['object']} {b['source'] or '-'} -> {b['dest'] or '-'} "
                         f"@{b['trigger']}: " + ", ".join(f for f in flags if f))
    o = summary["overall"]
    lines.append("")
    lines.append("overall: " + ", ".join(f"{p} SR {_fmt(o[p]['sr'])} GCR {_fmt(o[p]['gcr'])} "
                                         f"({o[p]['episodes']} episodes)" for p in probes))
    lines.append(f"moves: {o['moves']} ({o['other_room_moves']} to another room, "
                 f"{o.get('other_room_moves_seen', 0)} of them seen in part by the ego), bursts that failed: "
                 f"{o['failed_bursts']}; pre-exploration steps per m2 of free floor, median: "
                 f"{_fmt(o['explore_steps_per_m2_median'])}")
    lines.append(f"fresh-oracle failures: {o['fresh_failures']} tasks, {o['fresh_failures_unperceivable']} of them "
                 "with a target no standing pose shows with enough pixels (the task's; the rest are the body's)")
    if o.get("stale_sr_by_kind"):
        lines.append("stale-oracle SR by displacement kind: " + ", ".join(
            f"{k} {_fmt(v['sr'])} ({v['tasks']} tasks)" for k, v in o["stale_sr_by_kind"].items()))
    for tg in o["targets"].values():
        verdict = {True: "met", False: "NOT MET", None: "n/a"}[tg["met"]]
        lines.append(f"  {verdict:<8}{tg['what']}: {_fmt(tg['value'])} (target {tg['op']} {tg['bound']:g})")
    return lines


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.1f}" if isinstance(v, float) else str(v)
