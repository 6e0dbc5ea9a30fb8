"""HitMem's hierarchical temporal 3D memory G_t = (V_t, E_t) (paper, "Hierarchical Temporal 3D Memory").

Per percept (one frame's detections and agent sightings; ``HierarchicalMemory.update``):

1. Each detection (>= ``min_points`` points) looks for an existing node to fuse into. Candidates come from an xy
   hash grid (``grid_cell_m`` = 1 m cells; each node is registered in every cell its xy box touches), so the work
   per detection depends on how many nodes are *near* it, not on the size of the graph. A candidate must pass, in
   this order (cheapest first): its box overlaps the detection's box grown by eps; the centroid gate
   |c_det - c_node| <= gate_m (0.5 m) + 0.5 max(diag_det, diag_node); the semantic gate
   cos(F_node, f_det) >= fuse_min_cos (0.4); then the bidirectional ICP test of ``fusion.py``
   (S_fwd >= 0.6 and S_bwd <= 0.3; open3d ICP only where the identity alignment is ambiguous or would merge new
   surface). Among accepting nodes the one with the largest S_fwd - S_bwd wins. A node
   fuses at most one detection per frame (instances in one frame are distinct by segmentation).
   No match -> a new node: F = f_det, points, centroid, box, first_seen = last_seen = tick, n_obs = 1.
2. Role: carrier iff cos(F, e_carrier) > theta_sem (the embedding of "furniture or appliances for holding objects";
   or a user ``is_carrier(F)`` callable). Re-checked when F changes; a flip re-wires only that node's edges.
3. Edges: a carried node gets the edge  argmax_c S_support(c, v) -> v  over carriers whose xy box overlaps its own,
   if that maximum > theta_sup (0.5); otherwise it joins the unassigned set C_u. Unassigned nodes are re-evaluated
   locally (grid neighbours only, never a global rebuild) when a carrier over them appears, gains points, or when
   they themselves gain points; children of a pruned or demoted carrier become unassigned and are re-evaluated.
   An assigned node keeps its edge (stable structure) until its carrier is pruned or demoted.
4. External-agent sightings go to the trajectory, kept sorted by tick (stable for equal ticks), whatever the arrival
   order (paper: agent nodes ordered chronologically by activeness, which for one decay rate is the tick order).

Activeness and decay: ``decay.py`` (A = exp(-lambda (t - T_last)), lambda = 0 for carriers, lambda_base / eta for
the rest, eta = max(1, S / 20 m^2), S = the mapped area of ``mapped_area_m2``). Fusion refreshes T_last, so A = 1.

The memory sees only ``perception.types`` (points, labels, embeddings, camera pose, ticks); it never imports
``hitmem_cli.sim`` (the honesty rule). Deleting stale nodes is retrieval's job (``prune`` after a failed
verification): a moved object simply appears as a new node elsewhere.
"""

from __future__ import annotations

import bisect
import dataclasses
import math
import time
from collections import OrderedDict
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np

from hitmem_cli.memory import decay
from hitmem_cli.memory.fusion import (
    FrameOcclusion,
    FusionParams,
    LazyTree,
    NearTree,
    bidirectional_match,
    bounds,
    fuse_feature,
    merge_points,
    voxel_keys,
)
from hitmem_cli.memory.support import CarrierGeometry, SupportParams, support_terms

if TYPE_CHECKING:  # duck-typed at run time: importing the memory must not pull in perception's encoder
    from hitmem_cli.perception.types import Detection, Percept

CARRIER = "carrier"
CARRIED = "carried"


@dataclass(eq=False)  # holds an array: no field-wise ==
class MemoryConfig:
    """Every knob of the memory. Paper values where the paper gives one ("More Details in Experiments").

    Carrier test: give ``carrier_embedding`` (unit (D,) text embedding of the carrier prompt, e.g. from
    ``hitmem_cli.perception.embeddings``: encode(CARRIER_PROMPT)) together with ``theta_sem`` (encoder-specific:
    the paper's 0.6 is for CLIP; perception calibrates THETA_SEM for its encoder), or an ``is_carrier(F) -> bool``
    callable, which then wins.
    """

    carrier_embedding: np.ndarray | None = None
    theta_sem: float = 0.6  # paper (CLIP); pass the calibrated value for the encoder actually used
    is_carrier: Callable[[np.ndarray], bool] | None = None
    # Size prior, an adaptation of the paper's purely semantic carrier test: a node whose observed box has at least
    # this footprint and height is a carrier even below theta_sem. With a text encoder (not the paper's CLIP) the
    # semantic test puts Sink, StoveBurner, Microwave, Toilet and Bathtub below the threshold, and what rests on
    # them would stay unassigned; no carried category of the vocabulary is this big (the largest footprints,
    # Pillow 0.2 m^2 and Pan 0.12 m^2, are under 0.25 m tall). 0 disables the prior (the paper's test alone).
    carrier_min_footprint_m2: float = 0.15
    carrier_min_height_m: float = 0.25
    theta_sup: float = 0.5  # paper: edge only if max support score > this
    support: SupportParams = field(default_factory=SupportParams)  # weights 0.35/0.35/0.2/0.1 and constants
    lambda_base: float = 0.1  # paper: baseline decay rate per tick for carried objects (0 disables decay)
    eta_ref_area_m2: float = decay.ETA_REF_AREA_M2  # eta = max(1, area / this)
    scale_decay: bool = True  # paper: lambda = lambda_base / eta(S); False: eta = 1 (Fig. 5's fixed rates)
    scene_area_m2: float | None = None  # fix the mapped area (ablations, tests); None = measure it
    sigma_fwd: float = 0.6  # paper: forward ICP score threshold (>=)
    sigma_bwd: float = 0.3  # paper: backward ICP score threshold (<=)
    match_eps_m: float = 0.05  # inlier distance of both ICP scores (two voxels)
    bwd_margin_m: float = 0.15  # detection region growth for the backward score
    bwd_visibility: bool = True  # node points occluded in this frame (depth image) do not count against a match
    fov_deg: float | None = 90.0  # camera field of view (square image); node points outside it do not count
    #                               either (None: no frustum test). Taken from the percept's intrinsics when
    #                               it has them; this value is for percepts without (synthetic ones).
    icp_refine: str = "ambiguous"  # "ambiguous" | "always" | "never" (see fusion.py)
    icp_max_iter: int = 15
    icp_novel: float = 0.1  # identity matches adding more new points than this fraction get ICP-aligned first
    score_points: int = 256  # ICP scores are estimated on spread subsamples of this many points
    fuse_min_cos: float = 0.4  # semantic veto: cos(F_node, f_det) below this never fuses. Measured with MiniLM
    #   on "a photo of a {label}" over the 74-label vocabulary: look-alike pairs 0.42-0.92 (they must still fuse,
    #   perception confuses them), other pairs median 0.42, 90th pct 0.53; so 0.4 vetoes about half of the
    #   unrelated pairs and no look-alike, and geometry (the ICP scores) decides the rest. Encoder-specific.
    same_label_cos: float = 0.95  # _same_instance: this close in label embedding (the same perceived label) ...
    same_box_overlap: float = 0.5  # ... and 3D boxes sharing this much of the smaller one: fuse anyway (1 = off)
    gate_m: float = 0.5  # centroid gate: |dc| <= gate_m + 0.5 * larger box diagonal
    voxel_m: float = 0.025  # base voxel of node point clouds (ConceptGraphs uses the same)
    max_points_per_node: int = 3000  # above this a node is re-voxelised coarser
    min_points: int = 3  # detections with fewer (downsampled) points are ignored: too unreliable to make a node.
    #                     Perception's own floor is 16 valid raw points and 3 voxels; a 2 cm watch at 2 m is 4 voxels
    min_score: float = 0.0  # detections below this confidence are ignored
    one_detection_per_node: bool = True  # a node absorbs at most one detection per frame
    grid_cell_m: float = 1.0  # xy hash-grid cell for the spatial index
    cam_cell_m: float = 0.5  # mapped-area points (box corners, camera positions) are kept one per cell this size

    def __post_init__(self) -> None:
        if self.carrier_embedding is not None:
            e = np.asarray(self.carrier_embedding, dtype=np.float64).ravel()
            n = float(np.linalg.norm(e))
            if n == 0:
                raise ValueError("carrier_embedding must be non-zero")
            self.carrier_embedding = (e / n).astype(np.float32)
        for name in ("theta_sup", "sigma_fwd", "sigma_bwd"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"{name} must be in [0, 1], got {v}")
        if self.lambda_base < 0:
            raise ValueError(f"lambda_base must be >= 0, got {self.lambda_base}")
        if self.voxel_m <= 0 or self.grid_cell_m <= 0 or self.max_points_per_node < 16:
            raise ValueError("voxel_m and grid_cell_m must be > 0 and max_points_per_node >= 16")
        self.fusion_params()  # validates icp_refine and the rest early

    def fusion_params(self) -> FusionParams:
        return FusionParams(
            sigma_fwd=self.sigma_fwd,
            sigma_bwd=self.sigma_bwd,
            eps_m=self.match_eps_m,
            bwd_margin_m=self.bwd_margin_m,
            icp_refine=self.icp_refine,
            icp_max_iter=self.icp_max_iter,
            icp_novel=self.icp_novel,
            max_score_points=self.score_points,
        )


@dataclass(eq=False)
class Node:
    """One object instance in memory. ``points`` are world-frame, ``feature`` (F_i) a float32 unit vector."""

    id: int
    feature: np.ndarray = field(repr=False)
    points: np.ndarray = field(repr=False)
    position: np.ndarray  # (3,) centroid of points
    dims: np.ndarray  # (3,) axis-aligned extents
    bbox_min: np.ndarray = field(repr=False)
    bbox_max: np.ndarray = field(repr=False)
    first_seen: int
    last_seen: int  # T_last
    n_obs: int = 1
    role: str = CARRIED
    label_counts: dict[str, int] = field(default_factory=dict)
    parent: int | None = None  # carrier id (carried nodes only)
    children: set[int] = field(default_factory=set)  # carried ids (carriers only)
    voxel_m: float = 0.025
    _tree: NearTree | None = field(default=None, repr=False, compare=False)
    _keys: np.ndarray | None = field(default=None, repr=False, compare=False)
    _geom: CarrierGeometry | None = field(default=None, repr=False, compare=False)
    box: tuple = field(default=((0.0,) * 3, (0.0,) * 3), init=False, repr=False, compare=False)  # bbox as floats
    diag: float = field(default=0.0, init=False, repr=False, compare=False)  # |dims|

    @property
    def F(self) -> np.ndarray:
        return self.feature

    @property
    def label(self) -> str:
        """Most frequent perceived label (ties: the one seen first)."""
        return max(self.label_counts.items(), key=lambda kv: kv[1])[0] if self.label_counts else ""

    @property
    def is_carrier(self) -> bool:
        return self.role == CARRIER

    @property
    def tree(self) -> NearTree:
        if self._tree is None:
            self._tree = NearTree(self.points)
        return self._tree

    @property
    def keys(self) -> np.ndarray:
        """Sorted unique voxel keys of the points at ``voxel_m`` (``fusion.voxel_keys``), for merging."""
        if self._keys is None:
            self._keys = np.unique(voxel_keys(self.points, self.voxel_m))
        return self._keys

    def geometry(self, params: SupportParams) -> CarrierGeometry:
        if self._geom is None:
            self._geom = CarrierGeometry(self.points, params, self.voxel_m)
        return self._geom

    def _set_points(self, pts: np.ndarray, keys: np.ndarray | None = None) -> None:
        self.points = pts
        self._keys = keys
        self.bbox_min, self.bbox_max = bounds(pts)
        self.position = pts.mean(axis=0)
        self.dims = self.bbox_max - self.bbox_min
        self.box = (tuple(self.bbox_min.tolist()), tuple(self.bbox_max.tolist()))
        self.diag = _norm(self.dims)
        self._tree = None
        self._geom = None

    def summary(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "label": self.label,
            "role": self.role,
            "position": [round(float(x), 3) for x in self.position],
            "dims": [round(float(x), 3) for x in self.dims],
            "n_points": int(len(self.points)),
            "n_obs": self.n_obs,
            "first_seen": self.first_seen,
            "last_seen": self.last_seen,
            "parent": self.parent,
            "children": sorted(self.children),
        }


@dataclass
class UpdateStats:
    """What one ``update`` did. ``icp_evals`` counts (detection, node) pairs that reached the ICP scoring;
    ``icp_runs`` those that actually ran open3d ICP; ``pruned`` counts ``prune`` calls since the last update."""

    tick: int = 0
    detections: int = 0
    skipped: int = 0
    fused: int = 0
    created: int = 0
    pruned: int = 0
    candidates: int = 0  # nodes returned by the spatial index before the gates
    icp_evals: int = 0
    icp_runs: int = 0
    support_evals: int = 0
    assigned: int = 0  # edges made or changed this update
    agents: int = 0
    ms: float = 0.0


class _XYGrid:
    """Hash grid over xy: node id -> the cells its xy box covers. Insert/remove/query cost ~ cells touched."""

    def __init__(self, cell: float):
        self.cell = float(cell)
        self._cells: dict[tuple[int, int], set[int]] = {}
        self._span: dict[int, tuple[int, int, int, int]] = {}

    def _range(self, lo: np.ndarray, hi: np.ndarray) -> tuple[int, int, int, int]:
        c = self.cell
        return (int(np.floor(lo[0] / c)), int(np.floor(lo[1] / c)), int(np.floor(hi[0] / c)), int(np.floor(hi[1] / c)))

    def put(self, nid: int, lo: np.ndarray, hi: np.ndarray) -> None:
        span = self._range(lo, hi)
        if self._span.get(nid) == span:
            return
        self.remove(nid)
        self._span[nid] = span
        x0, y0, x1, y1 = span
        for ix in range(x0, x1 + 1):
            for iy in range(y0, y1 + 1):
                self._cells.setdefault((ix, iy), set()).add(nid)

    def remove(self, nid: int) -> None:
        span = self._span.pop(nid, None)
        if span is None:
            return
        x0, y0, x1, y1 = span
        for ix in range(x0, x1 + 1):
            for iy in range(y0, y1 + 1):
                s = self._cells.get((ix, iy))
                if s is not None:
                    s.discard(nid)
                    if not s:
                        del self._cells[(ix, iy)]

    def query(self, lo: np.ndarray, hi: np.ndarray) -> set[int]:
        x0, y0, x1, y1 = self._range(lo, hi)
        out: set[int] = set()
        for ix in range(x0, x1 + 1):
            for iy in range(y0, y1 + 1):
                s = self._cells.get((ix, iy))
                if s:
                    out |= s
        return out


def _norm(v: np.ndarray) -> float:
    """``float(np.linalg.norm(v))`` of a float64 vector (the same sqrt of the same dot), without its overhead."""
    return math.sqrt(v.dot(v))


def _unit(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64).ravel()
    n = _norm(v)
    return (v / n if n > 0 else v).astype(np.float32)


class HierarchicalMemory:
    """The carrier -> carried memory graph with decay, fusion and the external-agent trajectory."""

    def __init__(self, config: MemoryConfig):
        if config.is_carrier is None and config.carrier_embedding is None:
            raise ValueError(
                "MemoryConfig needs carrier_embedding (+ theta_sem) or an is_carrier callable; take them from "
                "hitmem_cli.perception.embeddings (encode CARRIER_PROMPT, THETA_SEM)"
            )
        self.config = config
        self._fusion = config.fusion_params()
        self._nodes: dict[int, Node] = {}
        self._next_id = 0
        self._grid = _XYGrid(config.grid_cell_m)
        self._unassigned: set[int] = set()
        self._traj_ticks: list[int] = []
        self._traj_pos: list[np.ndarray] = []
        self._area_pts: dict[tuple[int, int], tuple[float, float]] = {}  # first xy seen per 0.5 m cell
        self._area_dirty = False
        self._now = 0
        self._rows = FeatureRows()
        self._dirty: set[int] = set()  # nodes whose feature, T_last or role changed, or that were pruned
        self._area_cache: float | None = None
        self._pruned_since_update = 0

    # ------------------------------------------------------------------ update

    def update(self, percept: Percept) -> UpdateStats:
        """Fuse one frame's detections and agent sightings into the memory."""
        t0 = time.perf_counter()
        cfg = self.config
        tick = int(percept.tick)
        st = UpdateStats(tick=tick, pruned=self._pruned_since_update)
        self._pruned_since_update = 0
        self._now = max(self._now, tick)
        if percept.cam_pos is not None:
            cp = np.asarray(percept.cam_pos, dtype=np.float64).ravel()
            self._add_area_point(float(cp[0]), float(cp[1]))

        dets = [d for d in percept.detections]
        st.detections = len(dets)
        usable: list[tuple[Detection, np.ndarray]] = []
        for d in dets:
            pts = np.asarray(d.points, dtype=np.float64).reshape(-1, 3)
            if len(pts) < cfg.min_points or float(d.score) < cfg.min_score:
                st.skipped += 1
                continue
            usable.append((d, pts))
        occ = FrameOcclusion(
            percept.cam_pos,
            [p for _, p in usable],
            cfg.voxel_m,
            cfg.match_eps_m,
            cam_rot=percept.cam_rot,
            fov_deg=self._fov(percept),
            occlusion=cfg.bwd_visibility,
            depth=getattr(percept, "depth", None),
            intrinsics=getattr(percept, "intrinsics", None),
        )

        touched: set[int] = set()
        to_assign: set[int] = set()
        grown_carriers: set[int] = set()
        for det, pts in usable:
            emb = _unit(det.embedding)
            best: tuple[Node, Any] | None = None
            lazy = LazyTree(pts)  # its tree and bounds, shared by the gate and this detection's candidates
            cands = self._fusion_candidates(lazy, emb, touched if cfg.one_detection_per_node else set(), st)
            for node in cands:
                st.icp_evals += 1
                res = bidirectional_match(pts, node.points, node.tree, self._fusion, occ, lazy, node.voxel_m)
                st.icp_runs += int(res.icp_ran)
                if not res.accepted and self._same_instance(node, pts, emb):
                    res = dataclasses.replace(res, accepted=True, reason="same box")
                if res.accepted and (best is None or res.quality > best[1].quality):
                    best = (node, res)
            if best is not None:
                node, res = best
                added = self._fuse(node, det, emb, res, tick)
                st.fused += 1
                touched.add(node.id)
                if added:
                    if node.is_carrier:
                        grown_carriers.add(node.id)
                    elif node.parent is None:
                        to_assign.add(node.id)  # more points: maybe it is supported now
                to_assign |= self._refresh_role(node, grown_carriers)
            else:
                node = self._create(det, pts, emb, tick)
                st.created += 1
                touched.add(node.id)
                if node.is_carrier:
                    grown_carriers.add(node.id)
                else:
                    to_assign.add(node.id)

        # carriers that appeared or grew: unassigned objects over them get another chance (locally)
        for cid in sorted(grown_carriers):
            c = self._nodes.get(cid)
            if c is None or not c.is_carrier:
                continue
            tol = cfg.support.hull_tol
            for nid in self._grid.query(c.bbox_min[:2] - tol, c.bbox_max[:2] + tol):
                if nid in self._unassigned:
                    to_assign.add(nid)
        self._assign(to_assign, st)

        for s in percept.agents:
            self._add_sighting(int(s.tick), np.asarray(s.position, dtype=np.float64).ravel()[:3])
            st.agents += 1
        st.ms = (time.perf_counter() - t0) * 1e3
        return st

    def _fov(self, percept: Percept) -> float | None:
        """The frame's horizontal field of view: from its intrinsics when it has them, else ``fov_deg``."""
        K = getattr(percept, "intrinsics", None)
        if self.config.fov_deg is None or K is None:
            return self.config.fov_deg
        K = np.asarray(K, dtype=np.float64)
        return float(np.degrees(2.0 * np.arctan2(K[0, 2], K[0, 0])))

    def _same_instance(self, node: Node, pts: np.ndarray, emb: np.ndarray) -> bool:
        """Another view of the same thing that ICP could not align: the same perceived label (cosine >=
        ``same_label_cos``) and 3D boxes that overlap by >= ``same_box_overlap`` of the smaller one. A thin object
        seen from front and back (an open laptop, a towel) shares little surface but all of its box; two same-label
        objects side by side, an object moved away, or a small object on a big one of another label do not pass."""
        cfg = self.config
        if cfg.same_box_overlap >= 1.0 or float(node.feature @ emb) < cfg.same_label_cos:
            return False
        lo, hi = bounds(pts)
        pad = cfg.voxel_m / 2  # boxes of sparse, thin clouds: give each side half a voxel
        a_lo, a_hi, b_lo, b_hi = lo - pad, hi + pad, node.bbox_min - pad, node.bbox_max + pad
        inter = np.prod(np.clip(np.minimum(a_hi, b_hi) - np.maximum(a_lo, b_lo), 0.0, None))
        smaller = min(np.prod(a_hi - a_lo), np.prod(b_hi - b_lo))
        return bool(smaller > 0 and inter / smaller >= cfg.same_box_overlap)

    def _fusion_candidates(self, det: LazyTree, emb: np.ndarray, exclude: set[int], st: UpdateStats) -> list[Node]:
        cfg = self.config
        eps = cfg.match_eps_m
        lo, hi = det.bounds
        c = det.points.mean(axis=0)
        diag = _norm(hi - lo)
        lo_e, hi_e = lo - eps, hi + eps
        ids = self._grid.query(lo_e[:2], hi_e[:2])
        st.candidates += len(ids)
        (lx, ly, lz), (hx, hy, hz) = lo_e.tolist(), hi_e.tolist()
        out = []
        for nid in sorted(ids):
            if nid in exclude:
                continue
            n = self._nodes[nid]
            (ax, ay, az), (bx, by, bz) = n.box
            if bx < lx or by < ly or bz < lz or ax > hx or ay > hy or az > hz:
                continue  # boxes apart by more than eps: forward score would be 0
            gate = cfg.gate_m + 0.5 * max(diag, n.diag)
            if _norm(n.position - c) > gate:
                continue
            if float(n.feature @ emb) < cfg.fuse_min_cos:
                continue
            out.append(n)
        return out

    def _create(self, det: Detection, pts: np.ndarray, emb: np.ndarray, tick: int) -> Node:
        cfg = self.config
        voxel = cfg.voxel_m
        if len(pts) > cfg.max_points_per_node:
            pts, voxel, _, _ = merge_points(pts[:0], None, pts, voxel, cfg.max_points_per_node)
        lo, hi = bounds(pts)
        z = np.zeros(3)
        node = Node(
            id=self._next_id,
            feature=emb,
            points=pts.copy(),
            position=z,
            dims=z,
            bbox_min=z,
            bbox_max=z,
            first_seen=tick,
            last_seen=tick,
            n_obs=1,
            role=CARRIER if self._is_carrier(emb, hi - lo) else CARRIED,
            label_counts={str(det.label): 1},
            voxel_m=voxel,
        )
        node._set_points(node.points)
        self._next_id += 1
        self._nodes[node.id] = node
        self._dirty.add(node.id)
        self._grid.put(node.id, node.bbox_min[:2], node.bbox_max[:2])
        self._add_area_box(node)
        return node

    def _fuse(self, node: Node, det: Detection, emb: np.ndarray, res: Any, tick: int) -> int:
        cfg = self.config
        added = 0
        if res.novel_fraction > 0.0:  # no sampled point was new: the view adds no surface (fusion.py)
            pts, voxel, added, keys = merge_points(node.points, node.keys, res.aligned, node.voxel_m,
                                                   cfg.max_points_per_node)
        if added:
            node.voxel_m = voxel
            node._set_points(pts, keys)
            self._grid.put(node.id, node.bbox_min[:2], node.bbox_max[:2])
            self._add_area_box(node)
        node.feature = fuse_feature(node.feature, node.n_obs, emb)
        node.n_obs += 1
        node.last_seen = max(node.last_seen, tick)  # A(v, t) = 1 again
        self._dirty.add(node.id)
        lab = str(det.label)
        node.label_counts[lab] = node.label_counts.get(lab, 0) + 1
        return added

    def _is_carrier(self, f: np.ndarray, dims: np.ndarray | None = None) -> bool:
        cfg = self.config
        if cfg.is_carrier is not None:
            return bool(cfg.is_carrier(f))
        if float(f @ cfg.carrier_embedding) > cfg.theta_sem:
            return True
        # size prior: nothing with a furniture-sized footprint and height is carried by hand (see MemoryConfig)
        return (dims is not None and cfg.carrier_min_footprint_m2 > 0
                and float(dims[0] * dims[1]) >= cfg.carrier_min_footprint_m2
                and float(dims[2]) >= cfg.carrier_min_height_m)

    def _refresh_role(self, node: Node, grown_carriers: set[int]) -> set[int]:
        """Re-test the role after F changed; re-wire locally on a flip. Returns nodes needing assignment."""
        role = CARRIER if self._is_carrier(node.feature, node.dims) else CARRIED
        if role == node.role:
            return set()
        node.role = role
        self._dirty.add(node.id)
        if role == CARRIER:  # was carried: drop its own parent edge, it may now carry others
            self._detach(node)
            self._unassigned.discard(node.id)
            grown_carriers.add(node.id)
            return set()
        orphans = set(node.children)  # was a carrier: its children lose their parent
        for cid in orphans:
            self._detach(self._nodes[cid])
            self._unassigned.add(cid)
        node.children.clear()
        grown_carriers.discard(node.id)
        return orphans | {node.id}

    # ------------------------------------------------------------------ edges

    def _detach(self, node: Node) -> None:
        if node.parent is not None:
            p = self._nodes.get(node.parent)
            if p is not None:
                p.children.discard(node.id)
            node.parent = None

    def _attach(self, node: Node, carrier: Node) -> None:
        self._detach(node)
        node.parent = carrier.id
        carrier.children.add(node.id)
        self._unassigned.discard(node.id)

    def best_carrier(self, node: Node) -> tuple[int | None, float]:
        """argmax over nearby carriers of S_support(c, node) and its value (None, 0.0 when no carrier is near)."""
        cfg = self.config
        tol = cfg.support.hull_tol
        best_id, best_s = None, 0.0
        for cid in sorted(self._grid.query(node.bbox_min[:2] - tol, node.bbox_max[:2] + tol)):
            c = self._nodes[cid]
            if not c.is_carrier or cid == node.id:
                continue
            if np.any(c.bbox_max[:2] < node.bbox_min[:2] - tol) or np.any(c.bbox_min[:2] > node.bbox_max[:2] + tol):
                continue  # no xy overlap: S <= w_v + w_h < theta_sup (support.py)
            s = support_terms(node.points, c.geometry(cfg.support), cfg.support).score
            if s > best_s:
                best_id, best_s = cid, s
        return best_id, best_s

    def _assign(self, ids: Iterable[int], st: UpdateStats | None = None) -> None:
        for nid in sorted(set(ids)):
            node = self._nodes.get(nid)
            if node is None or node.is_carrier:
                continue
            cid, s = self.best_carrier(node)
            if st is not None:
                st.support_evals += 1
            if cid is not None and s > self.config.theta_sup:
                if node.parent != cid:
                    self._attach(node, self._nodes[cid])
                    if st is not None:
                        st.assigned += 1
            elif node.parent is None:
                self._unassigned.add(nid)

    # ------------------------------------------------------------------ trajectory

    def _add_sighting(self, tick: int, pos: np.ndarray) -> None:
        i = bisect.bisect_right(self._traj_ticks, tick)  # stable: equal ticks keep arrival order
        self._traj_ticks.insert(i, tick)
        self._traj_pos.insert(i, pos.copy())

    def _add_area_point(self, x: float, y: float) -> None:
        c = self.config.cam_cell_m
        cell = (int(np.floor(x / c)), int(np.floor(y / c)))
        if cell not in self._area_pts:
            self._area_pts[cell] = (x, y)
            self._area_dirty = True

    def _add_area_box(self, node: Node) -> None:
        (x0, y0), (x1, y1) = node.bbox_min[:2], node.bbox_max[:2]
        for x, y in ((x0, y0), (x0, y1), (x1, y0), (x1, y1)):
            self._add_area_point(float(x), float(y))

    @property
    def trajectory(self) -> list[tuple[int, np.ndarray]]:
        """External-agent sightings as (tick, position (3,)), ascending tick."""
        return [(t, p.copy()) for t, p in zip(self._traj_ticks, self._traj_pos, strict=True)]

    def trajectory_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """(ticks (K,) int64, positions (K, 3)) in tick order."""
        pos = np.array(self._traj_pos).reshape(-1, 3) if self._traj_pos else np.zeros((0, 3))
        return np.array(self._traj_ticks, dtype=np.int64), pos

    def trajectory_activeness(self, t: float | None = None) -> np.ndarray:
        """A of each sighting at time t, with the carried-object decay rate (agents move)."""
        ticks, _ = self.trajectory_arrays()
        return np.asarray(decay.activeness(self.now if t is None else t, ticks, self.carried_rate()), dtype=float)

    # ------------------------------------------------------------------ decay

    @property
    def now(self) -> int:
        """The latest tick seen in a percept."""
        return self._now

    def mapped_area_m2(self) -> float:
        """S: convex-hull area (m^2) of the xy points the ego has mapped, or ``scene_area_m2`` when configured.

        The points: the xy corners of every node box (when created or grown) and every camera position, one kept
        per ``cam_cell_m`` (0.5 m) cell, the first seen. So S only grows (pruning a node does not unmap the floor),
        costs nothing per frame once the home is explored, and is recomputed only when a new cell appears.
        """
        if self.config.scene_area_m2 is not None:
            return float(self.config.scene_area_m2)
        if self._area_dirty or self._area_cache is None:
            pts = np.array(list(self._area_pts.values()), dtype=np.float64).reshape(-1, 2)
            self._area_cache = decay.mapped_area_m2(pts)
            self._area_dirty = False
        return self._area_cache

    def eta(self) -> float:
        if not self.config.scale_decay:
            return 1.0
        return decay.eta(self.mapped_area_m2(), self.config.eta_ref_area_m2)

    def carried_rate(self) -> float:
        """lambda for non-carriers: lambda_base / eta(S)."""
        return decay.decay_rate(False, self.config.lambda_base, self.eta())

    def decay_rate(self, node: Node | int) -> float:
        node = self._get(node)
        return 0.0 if node.is_carrier else self.carried_rate()

    def activeness(self, node: Node | int, t: float | None = None) -> float:
        """A(v, t) = exp(-lambda(v) (t - T_last)); t defaults to ``now``."""
        node = self._get(node)
        return float(decay.activeness(self.now if t is None else t, node.last_seen, self.decay_rate(node)))

    def activeness_many(self, ids: Iterable[int], t: float | None = None) -> np.ndarray:
        """Vectorised A for a list of node ids."""
        ns = [self._nodes[i] for i in ids]
        last = np.array([n.last_seen for n in ns], dtype=np.float64)
        lam = np.array([0.0 if n.is_carrier else 1.0 for n in ns]) * self.carried_rate()
        return np.asarray(decay.activeness(self.now if t is None else t, last, lam), dtype=np.float64).reshape(-1)

    # ------------------------------------------------------------------ queries

    def _get(self, node: Node | int) -> Node:
        if isinstance(node, Node):
            return node
        try:
            return self._nodes[int(node)]
        except KeyError:
            raise KeyError(f"no node {node} in memory") from None

    def node(self, node_id: int) -> Node:
        return self._get(node_id)

    @property
    def nodes(self) -> Mapping[int, Node]:
        """Read-only id -> Node view."""
        return MappingProxyType(self._nodes)

    def carriers(self) -> list[Node]:
        """C_r, by id."""
        return [n for _, n in sorted(self._nodes.items()) if n.is_carrier]

    def carried(self) -> list[Node]:
        """C_d: carried nodes that have a carrier edge, by id (unassigned ones are in ``unassigned``)."""
        return [n for _, n in sorted(self._nodes.items()) if not n.is_carrier and n.parent is not None]

    def objects(self) -> list[Node]:
        """C_d and C_u together: every non-carrier node, by id."""
        return [n for _, n in sorted(self._nodes.items()) if not n.is_carrier]

    def children(self, carrier_id: int) -> list[Node]:
        """The carried nodes on/in a carrier, by id."""
        return [self._nodes[i] for i in sorted(self._get(carrier_id).children)]

    def parent(self, node_id: int) -> Node | None:
        p = self._get(node_id).parent
        return None if p is None else self._nodes[p]

    @property
    def unassigned(self) -> frozenset[int]:
        """C_u: ids of non-carrier nodes with no carrier edge."""
        return frozenset(self._unassigned)

    def nodes_near(self, point: np.ndarray, radius: float, role: str | None = None) -> list[Node]:
        """Nodes whose axis-aligned box is within radius of point (0 inside it), nearest first (ties by id)."""
        p = np.asarray(point, dtype=np.float64).ravel()[:3]
        r = float(radius)
        out = []
        for nid in self._grid.query(p[:2] - r, p[:2] + r):
            n = self._nodes[nid]
            if role is not None and n.role != role:
                continue
            d = float(np.linalg.norm(np.maximum(0.0, np.maximum(n.bbox_min - p, p - n.bbox_max))))
            if d <= r:
                out.append((d, nid, n))
        return [n for _, _, n in sorted(out, key=lambda x: (x[0], x[1]))]

    def feature_rows(self) -> FeatureRows:
        """Every node's F, T_last and role as rows of one array (see ``FeatureRows``), brought up to date by
        rewriting only the rows of the nodes changed since the last call."""
        if self._dirty:
            for nid in sorted(self._dirty):
                node = self._nodes.get(nid)
                if node is None:
                    self._rows.drop(nid)
                else:
                    self._rows.write(nid, node.feature, node.last_seen, node.is_carrier)
            self._dirty.clear()
        return self._rows

    def __len__(self) -> int:
        return len(self._nodes)

    def __contains__(self, node_id: object) -> bool:
        return node_id in self._nodes

    def __iter__(self):
        return iter([n for _, n in sorted(self._nodes.items())])

    # ------------------------------------------------------------------ pruning

    def prune(self, node_id: int) -> Node:
        """Delete a node and its edges (retrieval, after a failed verification). Its children become unassigned
        and are re-evaluated against the remaining carriers near them. Returns the removed node."""
        node = self._get(node_id)
        del self._nodes[node.id]
        self._dirty.add(node.id)
        self._grid.remove(node.id)
        self._unassigned.discard(node.id)
        self._detach(node)
        orphans = sorted(node.children)
        for cid in orphans:
            child = self._nodes[cid]
            child.parent = None
            self._unassigned.add(cid)
        node.children = set()
        self._assign(orphans)
        self._pruned_since_update += 1
        return node

    # ------------------------------------------------------------------ debugging

    def to_dict(self, with_nodes: bool = True) -> dict[str, Any]:
        """A JSON-able summary (counts, decay scale, the carrier -> carried tree, nodes)."""
        carriers = self.carriers()
        d: dict[str, Any] = {
            "now": self.now,
            "n_nodes": len(self._nodes),
            "n_carriers": len(carriers),
            "n_carried": sum(1 for n in self._nodes.values() if not n.is_carrier and n.parent is not None),
            "n_unassigned": len(self._unassigned),
            "n_edges": sum(len(c.children) for c in carriers),
            "trajectory_len": len(self._traj_ticks),
            "mapped_area_m2": round(self.mapped_area_m2(), 3),
            "eta": round(self.eta(), 4),
            "tree": {f"{c.id}:{c.label}": [f"{k.id}:{k.label}" for k in self.children(c.id)] for c in carriers},
            "unassigned": [f"{i}:{self._nodes[i].label}" for i in sorted(self._unassigned)],
        }
        if with_nodes:
            d["nodes"] = [n.summary() for _, n in sorted(self._nodes.items())]
        return d


def row_dots(F: np.ndarray, q: np.ndarray) -> np.ndarray:
    """F @ q with each row's dot product computed on its own (einsum), so a node's score is the same bits whichever
    other rows share the array; BLAS gemv's is not (measured: its last bit depends on the row's place in the
    matrix). Retrieval's rows must not depend on that, nor on the order nodes were stored in."""
    return np.einsum("ij,j->i", F, np.asarray(q, dtype=np.float64))


class FeatureRows:
    """Node features (float64, widened exactly from the nodes' float32), T_last and role, one row per node, kept
    in step with the graph incrementally (``HierarchicalMemory.feature_rows``): a new node takes a free row or
    appends one (the arrays double when full), a changed node rewrites its row, a pruned node frees it. So
    retrieval scores every node with one product over a table that costs O(changed nodes) per frame to maintain,
    not O(nodes). Row order is storage order, not id order: readers break ties by ``ids``. ``dots`` keeps the
    products of the last few query vectors and recomputes only the rows written since (a search asks the same
    query after every step; ``row_dots`` makes the kept and the recomputed rows the same bits as a full product).

    ``ids[r]`` is the node of row r, -1 for a free row; only the first ``n`` rows were ever used."""

    QUERIES_KEPT = 8

    def __init__(self) -> None:
        self.ids = np.full(0, -1, dtype=np.int64)
        self.F = np.zeros((0, 0))
        self.last = np.zeros(0)
        self.carrier = np.zeros(0, dtype=bool)
        self.n = 0
        self._row: dict[int, int] = {}
        self._free: list[int] = []
        self._stamp = np.zeros(0, dtype=np.int64)  # per row: the write count when it was last written
        self._writes = 0
        self._dots: OrderedDict[bytes, tuple[int, np.ndarray]] = OrderedDict()  # query -> (write count, dots)

    def write(self, nid: int, feature: np.ndarray, last_seen: int, is_carrier: bool) -> None:
        r = self._row.get(nid)
        if r is None:
            r = self._free.pop() if self._free else self._append()
            self._row[nid] = r
        f = np.asarray(feature, dtype=np.float32).ravel()
        if self.F.shape[1] != len(f):
            if self.n > len(self._free) + 1:
                raise ValueError(f"node {nid}: feature of length {len(f)}, the others have {self.F.shape[1]}")
            self.F = np.zeros((len(self.ids), len(f)))
        self.ids[r], self.F[r], self.last[r], self.carrier[r] = nid, f, float(last_seen), bool(is_carrier)
        self._writes += 1
        self._stamp[r] = self._writes

    def drop(self, nid: int) -> None:
        r = self._row.pop(nid, None)
        if r is not None:
            self.ids[r] = -1
            self.carrier[r] = False
            self._free.append(r)

    def _append(self) -> int:
        if self.n == len(self.ids):
            cap = max(16, 2 * self.n)
            grow = cap - self.n
            self.ids = np.concatenate([self.ids, np.full(grow, -1, dtype=np.int64)])
            self.F = np.concatenate([self.F, np.zeros((grow, self.F.shape[1]))])
            self.last = np.concatenate([self.last, np.zeros(grow)])
            self.carrier = np.concatenate([self.carrier, np.zeros(grow, dtype=bool)])
            self._stamp = np.concatenate([self._stamp, np.zeros(grow, dtype=np.int64)])
        self.n += 1
        return self.n - 1

    def dots(self, q: np.ndarray) -> np.ndarray:
        """F_r . q for rows 0..n-1 (``row_dots``; free rows give 0), read-only."""
        q = np.asarray(q, dtype=np.float64).ravel()
        if self.n == 0:
            return np.zeros(0)
        key = q.tobytes()
        hit = self._dots.get(key)
        if hit is None:
            out = row_dots(self.F[: self.n], q)
        else:
            seen, out = hit
            stale = np.flatnonzero(self._stamp[: self.n] > seen)
            if len(stale):
                out = np.concatenate([out, np.zeros(self.n - len(out))])
                out[stale] = row_dots(self.F[stale], q)
            self._dots.move_to_end(key)
        out.setflags(write=False)
        self._dots[key] = (self._writes, out)
        while len(self._dots) > self.QUERIES_KEPT:
            self._dots.popitem(last=False)
        return out

    def rows_of(self, ids: Iterable[int]) -> np.ndarray:
        """The rows of the nodes ``ids`` (each once, in the order given)."""
        return np.array([self._row[i] for i in dict.fromkeys(int(i) for i in ids)], dtype=np.intp)

    def select(self, carriers: bool | None = None) -> np.ndarray:
        """Indices of the used rows (among 0..n-1), of carrier nodes only, of the others only, or all (None)."""
        live = self.ids[: self.n] >= 0
        if carriers is not None:
            live &= self.carrier[: self.n] == carriers
        return np.flatnonzero(live)
