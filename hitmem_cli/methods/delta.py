"""DELTA (Liu et al., boschresearch/DELTA) as a baseline memory: a label-only scene graph, built once, never updated.

What is kept from the public code (REFERENCE.md section 4)
----------------------------------------------------------
* The memory is a label-only 3-D scene graph: objects with a class, an id, a location, a parent and affordances.
  It is built before the task from the pre-exploration and is never re-observed afterwards: frames of the
  "execute" and "manipulate" phases are ignored (counted, nothing else), so a stale graph yields a stale plan.
* Matching is by label: a target is an instance whose class is exactly the target category (the paper:
  feature-based ConceptGraphs is more robust to misclassification than label-based DELTA). No similarity, no
  look-alikes: a Cup query never returns a Mug instance.
* The goal-relevant pruning of DELTA's pipeline: when the instruction names the carrier the target is on or in
  (``source``), the graph is pruned to the instances whose parent has that class.
* Planning over the stale graph: the plan visits the matching instances in order; after one is reported absent
  the next is tried, then there is nothing (no re-observation, no search for a lost object).

What is adapted, and why
------------------------
1. Building the graph from our perception. DELTA takes a given 3-D scene graph (from a dataset or a mapping
   system); here it is built from the pre-exploration's detections. A detection joins the instance of the same
   class whose box lies within ``fuse_gap_m`` = 0.1 m of the detection's box (the gap between the two axis-aligned
   boxes, 0 when they overlap: partial views of a sofa share its box although their centroids are metres apart,
   while two apples 20 cm apart on a table stay two instances); failing that, an instance of any class whose box
   overlaps the detection's with 3-D IoU >= ``same_place_iou`` = 0.5 (the same thing under another perceived
   label: perception reports a cup as a mug in ~10% of frames); else it starts a new instance. The class is the
   majority perceived label (ties: the label seen first). Points are kept as a voxelised union (``voxel_m`` =
   0.025 m) only to give each instance a location (their mean) and a box (for the ego to walk to and verify).
2. Parents. DELTA's objects have a parent room; the benchmark's scenes are rooms with furniture, and the
   instruction's context is the furniture ("the book on the sofa"), so the parent here is a carrier instance
   (category role "carrier" in ``hitmem_cli.vocabulary``), by a simple rule: among carriers whose xy footprint,
   grown by ``parent_margin_m`` = 0.05 m, contains the object's xy location and whose bottom is not above the
   object's bottom (+ ``parent_tol_m`` = 0.05 m), those whose top is below the object's bottom (+ tol: "on") are
   at gap = object bottom - carrier top, and those the object sits inside ("in": a fridge, a shelf's lower
   board) at gap 0; the smallest gap wins (ties: smaller footprint, then id). Carriers themselves have no parent.
3. Affordances come from the vocabulary (pickupable, openable, receptacle kind) of the class.
4. The LLM pipeline (PDDL domain, pruning, problem, sub-goal split, classical planner) is replaced by the
   project's shared planner and controller; what remains of it here is the pruning and the plan order. With a
   ``source`` whose pruning leaves nothing (the graph has the target only on other furniture), the pruning is
   dropped and all instances of the class are used (a pruned-empty problem would have no object to plan with).
   Among several instances, the plan takes them by id (the order the graph lists them).
5. ``kind="carrier"`` searches (furniture: a Put receptacle, an Open target) are the same exact-label lookup,
   with candidates of kind "carrier" (the controller scans and opens them). When the instruction names a landmark
   (``near``: "the side table next to the floor lamp"), the instances are ordered by xy distance to the nearest
   instance of the landmark's class, then by id: DELTA's LLM reads the graph's locations, and HitMem's furniture
   lookup uses the landmark the same way (``methods.hitmem.CarrierSearch``), so the comparison does not hinge on
   it (``use_near=false`` restores the plain id order). Object searches ignore ``near``, as HitMem's do.

Imports: numpy, ``hitmem_cli.memory.fusion`` (voxel downsampling), ``hitmem_cli.vocabulary``, the method
interface and the ``--set`` parser of ``methods.conceptgraphs``. Never ``hitmem_cli.sim`` (the honesty rule; a test
enforces it).
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hitmem_cli.memory.fusion import voxel_downsample
from hitmem_cli.methods.base import MemoryMethod, Search, config_from_params
from hitmem_cli.methods.retrieval import Candidate
from hitmem_cli.perception.types import Detection, Percept
from hitmem_cli.vocabulary import CATEGORIES

KINDS = ("object", "carrier")


@dataclass(frozen=True)
class DeltaConfig:
    """Every threshold of the graph construction (module docstring, 1 and 2)."""

    fuse_gap_m: float = 0.1  # same class: box-to-box gap at most this -> one instance
    same_place_iou: float = 0.5  # any class: 3-D IoU at least this -> one instance (a confused label)
    voxel_m: float = 0.025  # the union of an instance's points is voxelised at this
    parent_margin_m: float = 0.05  # a carrier's xy footprint is grown by this for the parent test
    parent_tol_m: float = 0.05  # vertical slack of the parent test ("top below the object's bottom")
    use_near: bool = True  # carrier searches: instances nearest the named landmark first (docstring, 5)

    def __post_init__(self) -> None:
        if self.fuse_gap_m < 0 or self.parent_margin_m < 0 or self.parent_tol_m < 0:
            raise ValueError("fuse_gap_m, parent_margin_m and parent_tol_m must be >= 0")
        if not 0 < self.same_place_iou <= 1:
            raise ValueError("same_place_iou must be in (0, 1]")
        if not self.voxel_m > 0:
            raise ValueError("voxel_m must be > 0")


def affordances(category: str) -> dict[str, Any]:
    """What the vocabulary says a class affords (unknown classes afford nothing)."""
    info = CATEGORIES.get(category)
    if info is None:
        return {"pickupable": False, "openable": False, "receptacle": None}
    return {"pickupable": info.pickupable, "openable": info.openable, "receptacle": info.receptacle}


def is_carrier(category: str) -> bool:
    info = CATEGORIES.get(category)
    return info is not None and info.role == "carrier"


def box_gaps(lo: np.ndarray, hi: np.ndarray, L: np.ndarray, H: np.ndarray) -> np.ndarray:
    """Euclidean gaps (N,) between the box (lo, hi) and the boxes (L, H: (N, 3)); 0 where they touch or overlap."""
    d = np.maximum(0.0, np.maximum(lo - H, L - hi))
    return np.linalg.norm(d, axis=1)


def box_ious(lo: np.ndarray, hi: np.ndarray, L: np.ndarray, H: np.ndarray, pad: float) -> np.ndarray:
    """3-D IoUs (N,) of the box (lo, hi) with the boxes (L, H), every box grown by ``pad`` on each side (so flat
    boxes have a volume)."""
    a0, a1, b0, b1 = lo - pad, hi + pad, L - pad, H + pad
    inter = np.prod(np.clip(np.minimum(a1, b1) - np.maximum(a0, b0), 0.0, None), axis=1)
    union = np.prod(a1 - a0) + np.prod(b1 - b0, axis=1) - inter
    return np.where(union > 0, inter / np.where(union > 0, union, 1.0), 0.0)


@dataclass(eq=False)
class Instance:
    """One object of the graph: id, label counts (class = the majority), voxelised points, box."""

    id: int
    points: np.ndarray
    labels: Counter = field(default_factory=Counter)
    n_detections: int = 1
    first_tick: int = 0
    bbox_min: np.ndarray = field(init=False, repr=False)
    bbox_max: np.ndarray = field(init=False, repr=False)
    location: np.ndarray = field(init=False, repr=False)  # the mean of the points
    cls: str = field(init=False)  # the majority perceived label (ties: the one seen first)

    def __post_init__(self) -> None:
        self.set_points(self.points)
        self.cls = self.labels.most_common(1)[0][0]

    def set_points(self, points: np.ndarray) -> None:
        self.points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        self.bbox_min = self.points.min(axis=0)
        self.bbox_max = self.points.max(axis=0)
        self.location = self.points.mean(axis=0)

    def add_label(self, label: str) -> None:
        self.labels[label] += 1
        self.cls = self.labels.most_common(1)[0][0]


class Delta(MemoryMethod):
    """DELTA's label-only scene graph from the pre-exploration (module docstring)."""

    name = "delta"

    def __init__(self, encoder, params: dict[str, Any] | None = None):
        self.config: DeltaConfig = config_from_params(DeltaConfig, params, self.name)
        self.encoder = encoder  # unused: the graph is label-only
        self.instances: list[Instance] = []
        self.frames_used = 0
        self.frames_ignored = 0
        self._next_id = 0
        self._parents: dict[int, int | None] | None = None  # computed on first use after the last explore frame
        self._build_ms = 0.0

    # ---- building ------------------------------------------------------------------------------------------

    def observe(self, percept: Percept, phase: str) -> None:
        if phase != "explore":  # DELTA never re-observes
            self.frames_ignored += 1
            return
        t0 = time.perf_counter()
        self.frames_used += 1
        for d in percept.detections:
            self._add(d, percept.tick)
        self._parents = None
        self._build_ms += (time.perf_counter() - t0) * 1e3

    def _add(self, det: Detection, tick: int) -> None:
        pts = np.asarray(det.points, dtype=np.float64).reshape(-1, 3)
        if len(pts) == 0:
            return
        cfg = self.config
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        best: Instance | None = None
        if self.instances:
            L = np.stack([i.bbox_min for i in self.instances])
            H = np.stack([i.bbox_max for i in self.instances])
            # 1. the same class, boxes within fuse_gap_m: the smallest gap, then the nearest location, then id
            gap = box_gaps(lo, hi, L, H)
            same = np.array([i.cls == det.label for i in self.instances]) & (gap <= cfg.fuse_gap_m)
            if same.any():
                dist = np.linalg.norm(np.stack([i.location for i in self.instances]) - pts.mean(axis=0), axis=1)
                k = min(np.flatnonzero(same), key=lambda k: (gap[k], dist[k], self.instances[k].id))
                best = self.instances[k]
            else:  # 2. any class at the same place (a confused label of the same thing): the highest IoU
                iou = box_ious(lo, hi, L, H, cfg.voxel_m / 2)
                k = int(np.argmax(iou))
                if iou[k] >= cfg.same_place_iou:
                    best = self.instances[k]
        if best is None:
            inst = Instance(id=self._next_id, points=voxel_downsample(pts, cfg.voxel_m),
                            labels=Counter({det.label: 1}), first_tick=int(tick))
            self._next_id += 1
            self.instances.append(inst)
            return
        inst = best
        inst.set_points(voxel_downsample(np.concatenate([inst.points, pts]), cfg.voxel_m))
        inst.add_label(det.label)
        inst.n_detections += 1

    def parents(self) -> dict[int, int | None]:
        """Instance id -> the id of its parent carrier, or None (module docstring, 2). Carriers map to None."""
        if self._parents is not None:
            return self._parents
        cfg = self.config
        carriers = [c for c in self.instances if is_carrier(c.cls)]
        out: dict[int, int | None] = {}
        for o in self.instances:
            out[o.id] = None
            if is_carrier(o.cls):
                continue
            xy, bottom = o.location[:2], float(o.bbox_min[2])
            cands = []
            for c in carriers:
                if not (np.all(xy >= c.bbox_min[:2] - cfg.parent_margin_m)
                        and np.all(xy <= c.bbox_max[:2] + cfg.parent_margin_m)):
                    continue
                if float(c.bbox_min[2]) > bottom + cfg.parent_tol_m:  # starts above the object (a wall cabinet)
                    continue
                top = float(c.bbox_max[2])
                gap = max(0.0, bottom - top) if top <= bottom + cfg.parent_tol_m else 0.0
                area = float(np.prod(c.bbox_max[:2] - c.bbox_min[:2]))
                cands.append((gap, area, c.id))
            if cands:
                out[o.id] = min(cands)[2]
        self._parents = out
        return out

    def instance(self, instance_id: int) -> Instance:
        for i in self.instances:
            if i.id == instance_id:
                return i
        raise KeyError(instance_id)

    def scene_graph(self) -> list[dict[str, Any]]:
        """The graph as DELTA's planner would read it (JSON-able): id, class, location, parent, affordances."""
        par = self.parents()
        out = []
        for i in self.instances:
            p = par[i.id]
            out.append({"id": i.id, "class": i.cls, "location": [round(float(x), 3) for x in i.location],
                        "parent": p, "parent_class": None if p is None else self.instance(p).cls,
                        "affordances": affordances(i.cls), "detections": i.n_detections})
        return out

    # ---- planning ------------------------------------------------------------------------------------------

    def plan(self, category: str, *, kind: str = "object", source: str | None = None,
             near: str | None = None) -> tuple[list[int], bool]:
        """The instance ids to try, in order, and whether the ``source`` pruning was applied."""
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        matches = sorted(i.id for i in self.instances if i.cls == category)
        if kind == "carrier":
            marks = [i.location[:2] for i in self.instances if near is not None and i.cls == near]
            if marks and self.config.use_near:
                m = np.array(marks)
                gap = {i: float(np.min(np.linalg.norm(m - self.instance(i).location[:2], axis=1))) for i in matches}
                matches.sort(key=lambda i: (gap[i], i))
            return matches, False
        if source is None:
            return matches, False
        par = self.parents()
        pruned = [i for i in matches if par[i] is not None and self.instance(par[i]).cls == source]
        return (pruned, True) if pruned else (matches, False)

    def search(self, category: str, *, kind: str = "object", source: str | None = None,
               near: str | None = None) -> Search:
        ids, pruned = self.plan(category, kind=kind, source=source, near=near)
        return DeltaSearch(self, category, ids, kind=kind, source=source, near=near, pruned=pruned)

    def stats(self) -> dict[str, Any]:
        par = self.parents()
        return {"memory_nodes": len(self.instances),
                "graph_carriers": sum(is_carrier(i.cls) for i in self.instances),
                "graph_with_parent": sum(p is not None for p in par.values()),
                "frames_used": self.frames_used, "frames_ignored": self.frames_ignored}

    def timing(self) -> dict[str, float]:
        return {"graph_build_ms": round(self._build_ms, 2)}


class DeltaSearch(Search):
    """The plan over the stale graph: its instances in order, each once; then None."""

    def __init__(self, delta: Delta, category: str, ids: list[int], *, kind: str = "object",
                 source: str | None = None, near: str | None = None, pruned: bool = False):
        self.delta, self.category, self.kind, self.source, self.near = delta, category, kind, source, near
        self.ids, self.pruned = list(ids), pruned
        self.tried: set[int] = set()
        self.attempts: list[dict[str, Any]] = []
        self.done = False

    def next(self) -> Candidate | None:
        if self.done:
            return None
        for i in self.ids:
            if i not in self.tried:
                inst = self.delta.instance(i)
                return Candidate(kind=self.kind, node_id=i, label=inst.cls, position=inst.location,
                                 bbox_min=inst.bbox_min.copy(), bbox_max=inst.bbox_max.copy(), score=1.0,
                                 stage="semantic", sim=1.0)
        return None

    def report(self, candidate: Candidate, found: bool) -> None:
        if self.done:
            raise RuntimeError("the search is over (the target was found)")
        self.tried.add(int(candidate.node_id))
        self.attempts.append(candidate.attempt(found))
        self.done = bool(found)

    def record(self) -> dict[str, Any]:
        return {"target": self.category, "source": self.source, "near": self.near, "plan": list(self.ids),
                "source_pruned": self.pruned, "attempts": [dict(a) for a in self.attempts], "found": self.done,
                "relocation_started": False, "relocation_found": False}
