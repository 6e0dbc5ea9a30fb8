"""ConceptGraphs (Gu et al., concept-graphs/concept-graphs) as a baseline memory: an object map that never forgets.

What is kept from the public code (REFERENCE.md section 4; ``conceptgraph/slam/utils.py`` and
``hydra_configs/base_mapping.yaml``; parameter names are the public config's)
----------------------------------------------------------------------------------------------------------------
* Detection filters: mask area >= ``mask_area_threshold`` = 25 px, >= ``min_points_threshold`` = 16 points (the
  code uses max(16, 5)), counted on the raw back-projected points before downsampling as the public code counts
  them (``Detection.raw_count``), box volume >= ``min_bbox_volume`` = 1e-6 m^3 (``bbox.volume() < 1e-6`` is
  dropped). The third 2-D filter (box <= 50% of the image) is applied by perception already (``perception.observer``).
* A detection's cloud is processed as ``init_process_pcd`` does: voxel downsampling at ``downsample_voxel_size`` =
  0.025 m, then DBSCAN (``dbscan_eps`` = 0.1 m, ``dbscan_min_points`` = 10; the labels of open3d's
  ``cluster_dbscan``, the call the public code makes, computed by ``memory.dbscan``) keeping the largest cluster;
  no cluster, or a largest cluster under 5 points, leaves the cloud as it was.
* An object = point cloud + box + mean visual feature + mean text feature + detection count + label counts.
* Association ("overlap" spatial similarity, ``match_method: sim_sum``, ``phys_bias: 0``): every detection of a
  frame is scored against the map as it was before the frame. spatial = the fraction of the detection's points
  within one voxel (0.025 m, strict ``<``) of the object's points, computed only for objects whose 3-D box meets
  the detection's (0 otherwise); visual = cosine of the features; total = spatial + visual. The best object is
  taken if total >= ``sim_threshold`` = 1.2, else the detection becomes a new object.
* Merge (``merge_obj2_into_obj1``): concatenate the points and voxel-downsample again, recompute the box, visual
  and text features = count-weighted means (re-normalised), detection counts and label counts add.
* Post-processing every ``denoise_interval`` = 20 frames: denoise every object (voxel + DBSCAN; a result under 4
  points keeps the old cloud), and every ``merge_interval`` = 20 frames ``merge_overlap_objects``: pairs by
  descending overlap ratio (fraction of object i's points within a voxel of object j), merged (i into j, with
  DBSCAN) when ratio > ``merge_overlap_thresh`` = 0.7, visual cosine > ``merge_visual_sim_thresh`` = 0.8 and text
  cosine > ``merge_text_sim_thresh`` = 0.8; stops at the first ratio <= 0.7.
* ``obj_min_detections`` = 3. The query: cosine between the query's text feature and each object's visual feature,
  best first. Nothing is ever deleted because it was not seen: an object the external agent moved stays where it
  was (a ghost) and its new place becomes a second object.

What is adapted, and why
------------------------
1. Features. No CLIP weights can be loaded offline (REFERENCE.md section 1), so the "visual" feature is what
   perception gives every method: the MiniLM embedding of the perceived label plus noise. The text feature is the
   encoder's embedding of ``label_text(perceived label)`` (the public code: CLIP's text embedding of the detector's
   class name). Consequence: same-category cosines are ~1.0 and look-alikes 0.42-0.92, so a same-label detection
   associates once spatial >= ~0.2 and a look-alike one needs more overlap; CLIP image features would be noisier.
2. Boxes are axis-aligned (the public "overlap" mode gates on oriented boxes, with axis-aligned ones as its own
   fallback). Two boxes "meet" when their closed intervals intersect on every axis, so a flat object's
   zero-thickness box is still tested (IoU would be 0/0 there).
3. ``obj_min_detections`` is a query-time filter, not a deletion. In ``base_mapping.yaml`` the filter runs only
   on the final map (``filter_interval: -1``, ``run_filter_final_frame: true``), and queries run on that final map.
   Here the map is queried while it is still being built (the ego maps as it executes), so objects seen fewer than
   3 times are hidden from queries but kept, free to reach 3 later.
4. ``merge_interval`` = 20 as REFERENCE.md states (``base_mapping.yaml`` merges only at the end, and uses 0.7 for
   the visual and text thresholds where the batch pipeline's config and REFERENCE.md use 0.8). In a merge round a
   pair is skipped when either object was already merged away in that round (the public loop checks only the
   target, which can merge a stale copy twice). Overlap ratio direction as ``compute_overlap_matrix``: the
   fraction of i's points near j, i merged into j (the later ``compute_overlap_matrix_general`` indexes it the
   other way round).
5. Denoising skips objects whose cloud did not change since their last denoise (our voxel grid is global, so
   re-voxelising is idempotent, and DBSCAN of a cloud that is already its own largest cluster keeps it).
6. Searching (the controller's loop, ``methods.base``): ``next()`` ranks the current map on every call (objects seen
   while walking count once they have 3 detections), best cosine first, ties by object id (ConceptGraphs has no
   notion of time, so no recency), with a floor ``min_sim`` = 0.70 on the cosine (the public query is an argmax
   with no floor; a floor is needed to say "nothing", and 0.70 is ``retrieval.RetrievalConfig.min_sim``, the
   calibrated MiniLM value: look-alikes such as Cup/Mug 0.81 pass, unrelated labels never do). Each object is
   offered once per search: one reported absent (or an object it was later merged into) is not offered again,
   although it stays in the map. No relocation strategy: when the ranked list is used up, ``next()`` is None.
7. ``kind="carrier"`` runs the same query over all objects (candidates of kind "carrier", so the controller
   scans and opens them). ``source`` is not used (the public query is a feature query). ``near`` (a landmark the
   instruction names: "the side table next to the floor lamp") is used as the planner on top of the map would use
   it, and exactly as HitMem's furniture lookup does (``methods.hitmem.CarrierSearch``), so that the comparison
   does not hinge on it: in carrier searches, the candidates within ``near_tie`` = 0.05 of the best cosine are
   ordered by xy distance to the nearest queryable object whose cosine to the landmark's label is >=
   ``near_min_sim`` = 0.9 (``use_near=false`` switches this off). Object searches ignore ``near``, as HitMem's do.
   The search record keeps both.
8. The map is built from the pre-exploration's frames and then frozen, as the paper runs it: "Static memory
   approaches (DELTA and ConceptGraphs) lack effective memory update mechanisms and rely primarily on outdated
   scene information despite environmental changes. [...] Their few successful cases occur only when object
   displacement is minor and the moved object remains visible from its original memorized position" (Results,
   Table 2), and "It constructs a static open-vocabulary 3D scene graph" (Baselines). The public pipeline maps a
   recorded sequence offline (``conceptgraph/slam/cfslam_pipeline_batch.py``) and the query runs on the finished
   map. So execution frames ("execute", "manipulate") are not mapped (``map_during_execution=false``); the shared
   body still verifies at the remembered place by perception, which is how a target moved nearby is still found.
   ``conceptgraphs-live`` (:class:`ConceptGraphsLive`) keeps mapping every frame of every phase, the behaviour of
   this file before the protocols issue (a moved object is added where it is seen anew, only the ghost stays); it
   is a registered method of its own, not part of ``--method all``, and its rows are an extra row of the report.
9. A candidate's position is the mean of the object's points and its box the axis-aligned box of the points.
   Raw detections are not capped at ``obj_pcd_max_points`` (5000): perception's clouds are voxelised already.

Cost: the per-detection DBSCAN is most of the mapping time, as the public config warns ("This operation is
heavy"). open3d's own ``cluster_dbscan`` took half of a long episode (living_room_2_t2: 22 of 45 s, 14 ms a call);
``memory.dbscan`` gives its labels in less than half the time (no reference row changed). ``--set
dbscan_remove_noise=false`` skips it (not the public default).

Imports: numpy, scipy, ``hitmem_cli.memory`` (DBSCAN, voxel downsampling, KD-trees),
``hitmem_cli.perception`` (types, label phrasing). Never ``hitmem_cli.sim`` (the honesty rule; a test enforces it).
"""

from __future__ import annotations

import statistics
import time
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hitmem_cli.memory.dbscan import dbscan_labels
from hitmem_cli.memory.fusion import NearTree, bounds, voxel_downsample
from hitmem_cli.methods.base import MemoryMethod, Search, config_from_params
from hitmem_cli.methods.retrieval import Candidate
from hitmem_cli.perception.embeddings import label_text
from hitmem_cli.perception.types import Detection, Percept

KINDS = ("object", "carrier")
_MIN_CLUSTER = 5  # pcd_denoise_dbscan: a largest cluster under this many points leaves the cloud as it was
_MIN_DENOISED = 4  # denoise_objects: a denoised cloud under this many points is replaced by the old one


@dataclass(frozen=True)
class ConceptGraphsConfig:
    """Every threshold; names as in the public ``base_mapping.yaml`` (``min_sim`` and ``min_bbox_volume`` are
    ours). Intervals <= 0 switch the periodic step off (the public -1)."""

    downsample_voxel_size: float = 0.025  # m; also the overlap distance
    mask_area_threshold: int = 25  # px
    min_points_threshold: int = 16
    min_bbox_volume: float = 1e-6  # m^3
    dbscan_remove_noise: bool = True
    dbscan_eps: float = 0.1  # m
    dbscan_min_points: int = 10
    sim_threshold: float = 1.2  # spatial + visual
    denoise_interval: int = 20  # frames
    merge_interval: int = 20  # frames
    merge_overlap_thresh: float = 0.7
    merge_visual_sim_thresh: float = 0.8
    merge_text_sim_thresh: float = 0.8
    obj_min_detections: int = 3
    min_sim: float = 0.70  # floor on the query cosine (docstring, 6)
    use_near: bool = True  # the landmark tie-break of carrier searches (docstring, 7)
    near_tie: float = 0.05  # carriers within this cosine of the best are ordered by distance to the landmark
    near_min_sim: float = 0.9  # an object is the landmark when its cosine to the landmark's label is this high
    map_during_execution: bool = False  # the paper's static map (docstring, 8); true: conceptgraphs-live

    def __post_init__(self) -> None:
        if not self.downsample_voxel_size > 0 or not self.dbscan_eps > 0:
            raise ValueError("downsample_voxel_size and dbscan_eps must be > 0")
        if self.dbscan_min_points < 1 or self.obj_min_detections < 1:
            raise ValueError("dbscan_min_points and obj_min_detections must be >= 1")
        if self.mask_area_threshold < 0 or self.min_points_threshold < 0 or self.min_bbox_volume < 0:
            raise ValueError("mask_area_threshold, min_points_threshold and min_bbox_volume must be >= 0")


def largest_cluster(points: np.ndarray, eps: float, min_points: int) -> np.ndarray:
    """``pcd_denoise_dbscan``: the points of the largest DBSCAN cluster (ties: the cluster found first); the input
    itself when every point is noise or the largest cluster has fewer than 5 points. The labels are open3d's
    ``cluster_dbscan``'s (``memory.dbscan``)."""
    pts = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
    lab = dbscan_labels(pts, eps, min_points)
    valid = lab[lab >= 0]
    if valid.size == 0:
        return pts
    counts = np.bincount(valid)
    keep = lab == int(np.argmax(counts))  # argmax: the first of equal clusters (numbered as open3d finds them)
    if int(keep.sum()) < _MIN_CLUSTER:
        return pts
    return pts[keep]


def _unit(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64).ravel()
    n = float(np.linalg.norm(v))
    return v / n if n > 0 else v


def _boxes_meet(lo: np.ndarray, hi: np.ndarray, lo2: np.ndarray, hi2: np.ndarray) -> np.ndarray:
    """Which boxes (lo, hi: (N, 3)) meet the box (lo2, hi2) (closed intervals on every axis)."""
    return np.all((lo <= hi2) & (lo2 <= hi), axis=1)


@dataclass(eq=False)
class MapObject:
    """One ConceptGraphs object: voxelised points (N, 3), unit visual and text features, counts."""

    id: int
    points: np.ndarray
    feature: np.ndarray
    text_feature: np.ndarray
    n_detections: int = 1
    labels: Counter = field(default_factory=Counter)
    first_tick: int = 0
    last_tick: int = 0
    denoised: bool = False  # the cloud is unchanged since it was last denoised
    bbox_min: np.ndarray = field(init=False, repr=False)
    bbox_max: np.ndarray = field(init=False, repr=False)
    _tree: NearTree | None = field(default=None, init=False, repr=False)

    def __post_init__(self) -> None:
        self.set_points(self.points, denoised=self.denoised)

    def set_points(self, points: np.ndarray, *, denoised: bool = False) -> None:
        self.points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        self.bbox_min, self.bbox_max = bounds(self.points)  # min / max(axis=0), the same values, faster
        self._tree = None
        self.denoised = denoised

    @property
    def tree(self) -> NearTree:
        if self._tree is None:
            self._tree = NearTree(self.points)
        return self._tree

    @property
    def label(self) -> str:
        """The most common perceived label (ties: the one seen first)."""
        return self.labels.most_common(1)[0][0]

    @property
    def centroid(self) -> np.ndarray:
        return self.points.mean(axis=0)


class ConceptGraphs(MemoryMethod):
    """The ConceptGraphs object map (module docstring) behind the controller's interface."""

    name = "conceptgraphs"

    def __init__(self, encoder, params: dict[str, Any] | None = None):
        self.config: ConceptGraphsConfig = config_from_params(ConceptGraphsConfig, params, self.name)
        self.encoder = encoder
        self.objects: list[MapObject] = []
        self.frames = 0
        self.merged_into: dict[int, int] = {}  # periodic merges: absorbed object id -> the id that absorbed it
        self.counts = Counter()  # detections kept / dropped by filter, new objects, associations, merges
        self._next_id = 0
        self._text_cache: dict[str, np.ndarray] = {}
        self._update_ms: list[float] = []

    # ---- mapping -------------------------------------------------------------------------------------------

    def _text_feature(self, label: str) -> np.ndarray:
        v = self._text_cache.get(label)
        if v is None:
            v = _unit(self.encoder.encode([label_text(label)])[0])
            self._text_cache[label] = v
        return v

    def _denoise(self, points: np.ndarray) -> np.ndarray:
        cfg = self.config
        pts = voxel_downsample(points, cfg.downsample_voxel_size)
        if cfg.dbscan_remove_noise:
            pts = largest_cluster(pts, cfg.dbscan_eps, cfg.dbscan_min_points)
        return pts

    def detection_object(self, det: Detection, tick: int) -> MapObject | None:
        """A filtered, processed detection as a one-detection object (id -1), or None when a filter drops it."""
        cfg = self.config
        if int(det.pixels) < cfg.mask_area_threshold:
            self.counts["dropped_mask_area"] += 1
            return None
        pts = np.asarray(det.points, dtype=np.float64).reshape(-1, 3)
        if det.raw_count < max(cfg.min_points_threshold, 5):
            self.counts["dropped_points"] += 1
            return None
        lo, hi = bounds(pts)
        if float(np.prod(hi - lo)) < cfg.min_bbox_volume:
            self.counts["dropped_volume"] += 1
            return None
        return MapObject(id=-1, points=self._denoise(pts), feature=_unit(det.embedding),
                         text_feature=self._text_feature(det.label), labels=Counter({det.label: 1}),
                         first_tick=int(tick), last_tick=int(tick), denoised=True)

    def similarities(self, dets: list[MapObject]) -> tuple[np.ndarray, np.ndarray]:
        """(spatial, visual), each (len(dets), len(objects)): the association terms against the current map."""
        n, m = len(dets), len(self.objects)
        spatial, visual = np.zeros((n, m)), np.zeros((n, m))
        if n == 0 or m == 0:
            return spatial, visual
        v = self.config.downsample_voxel_size
        lo = np.stack([o.bbox_min for o in self.objects])
        hi = np.stack([o.bbox_max for o in self.objects])
        F = np.stack([o.feature for o in self.objects])
        for j, d in enumerate(dets):
            visual[j] = F @ d.feature
            for i in np.flatnonzero(_boxes_meet(lo, hi, d.bbox_min, d.bbox_max)):
                dist, _ = self.objects[i].tree.query(d.points, k=1, distance_upper_bound=v)
                spatial[j, i] = float((dist < v).mean())
        return spatial, visual

    def _new(self, obj: MapObject) -> MapObject:
        obj.id = self._next_id
        self._next_id += 1
        self.objects.append(obj)
        self.counts["objects_created"] += 1
        return obj

    def _merge(self, into: MapObject, other: MapObject, *, dbscan: bool) -> None:
        """``merge_obj2_into_obj1``: points concatenated and re-voxelised (DBSCAN too when asked), features
        count-weighted and re-normalised, counts added."""
        n1, n2 = into.n_detections, other.n_detections
        pts = np.concatenate([into.points, other.points], axis=0)
        pts = self._denoise(pts) if dbscan else voxel_downsample(pts, self.config.downsample_voxel_size)
        into.set_points(pts, denoised=dbscan)
        into.feature = _unit(into.feature * n1 + other.feature * n2)
        into.text_feature = _unit(into.text_feature * n1 + other.text_feature * n2)
        into.n_detections = n1 + n2
        into.labels.update(other.labels)
        into.first_tick = min(into.first_tick, other.first_tick)
        into.last_tick = max(into.last_tick, other.last_tick)

    def observe(self, percept: Percept, phase: str) -> None:
        if phase != "explore" and not self.config.map_during_execution:
            self.counts["frames_not_mapped"] += 1  # the map is frozen after pre-exploration (docstring, 8)
            return
        t0 = time.perf_counter()
        self.frames += 1
        dets = [o for d in percept.detections if (o := self.detection_object(d, percept.tick)) is not None]
        self.counts["detections_kept"] += len(dets)
        if dets:
            spatial, visual = self.similarities(dets)
            total = spatial + visual
            before = list(self.objects)  # matches index the map as it was before this frame
            for j, d in enumerate(dets):
                if before and float(total[j].max()) >= self.config.sim_threshold:
                    self._merge(before[int(np.argmax(total[j]))], d, dbscan=False)
                    self.counts["associations"] += 1
                else:
                    self._new(d)
        cfg = self.config
        if cfg.denoise_interval > 0 and self.frames % cfg.denoise_interval == 0:
            self.denoise_objects()
        if cfg.merge_interval > 0 and self.frames % cfg.merge_interval == 0:
            self.merge_objects()
        self._update_ms.append((time.perf_counter() - t0) * 1e3)

    def denoise_objects(self) -> None:
        """``denoise_objects`` over the objects whose cloud changed since their last denoise."""
        for o in self.objects:
            if o.denoised or len(o.points) <= 1:
                continue
            pts = self._denoise(o.points)
            o.set_points(pts if len(pts) >= _MIN_DENOISED else o.points, denoised=True)

    def overlap_matrix(self) -> np.ndarray:
        """(n, n): [i, j] = fraction of object i's points within a voxel of object j's (0 where boxes do not meet,
        and on the diagonal)."""
        n = len(self.objects)
        out = np.zeros((n, n))
        if n < 2:
            return out
        v = self.config.downsample_voxel_size
        lo = np.stack([o.bbox_min for o in self.objects])
        hi = np.stack([o.bbox_max for o in self.objects])
        for j, oj in enumerate(self.objects):
            for i in np.flatnonzero(_boxes_meet(lo, hi, oj.bbox_min, oj.bbox_max)):
                if i != j:
                    dist, _ = oj.tree.query(self.objects[i].points, k=1, distance_upper_bound=v)
                    out[i, j] = float((dist < v).mean())
        return out

    def merge_objects(self) -> int:
        """``merge_overlap_objects``; returns how many objects were merged away."""
        cfg = self.config
        if len(self.objects) < 2 or cfg.merge_overlap_thresh <= 0:
            return 0
        ov = self.overlap_matrix()
        x, y = np.nonzero(ov)
        ratio = ov[x, y]
        order = np.lexsort((y, x, -ratio))  # descending ratio; ties in index order (deterministic)
        gone: set[int] = set()
        for i, j in zip(x[order], y[order], strict=True):
            if not ov[i, j] > cfg.merge_overlap_thresh:
                break
            if i in gone or j in gone:
                continue
            a, b = self.objects[i], self.objects[j]
            if (float(a.feature @ b.feature) > cfg.merge_visual_sim_thresh
                    and float(a.text_feature @ b.text_feature) > cfg.merge_text_sim_thresh):
                self._merge(b, a, dbscan=cfg.dbscan_remove_noise)
                self.merged_into[a.id] = b.id
                gone.add(int(i))
        if gone:
            self.objects = [o for k, o in enumerate(self.objects) if k not in gone]
            self.counts["objects_merged"] += len(gone)
        return len(gone)

    # ---- querying ------------------------------------------------------------------------------------------

    def resolve(self, object_id: int) -> int:
        """The id of the object that now holds ``object_id``'s detections (itself unless merged away)."""
        i = int(object_id)
        while i in self.merged_into:
            i = self.merged_into[i]
        return i

    def query(self, text_feature: np.ndarray, *, exclude: Iterable[int] = ()) -> list[tuple[MapObject, float]]:
        """Objects with >= ``obj_min_detections`` detections and cosine >= ``min_sim`` to ``text_feature``, not
        in ``exclude``, best first (ties: lower id)."""
        cfg = self.config
        excl = set(exclude)
        objs = [o for o in self.objects if o.n_detections >= cfg.obj_min_detections and o.id not in excl]
        if not objs:
            return []
        sims = np.stack([o.feature for o in objs]) @ _unit(text_feature)
        out = [(o, float(s)) for o, s in zip(objs, sims, strict=True) if s >= cfg.min_sim]
        return sorted(out, key=lambda t: (-t[1], t[0].id))

    def object(self, object_id: int) -> MapObject | None:
        for o in self.objects:
            if o.id == object_id:
                return o
        return None

    def search(self, category: str, *, kind: str = "object", source: str | None = None,
               near: str | None = None) -> Search:
        return ConceptGraphsSearch(self, category, kind=kind, source=source, near=near)

    def stats(self) -> dict[str, Any]:
        k = self.config.obj_min_detections
        return {"memory_nodes": len(self.objects),
                "memory_objects_queryable": sum(o.n_detections >= k for o in self.objects),
                "frames": self.frames, "objects_merged": int(self.counts["objects_merged"])}

    def timing(self) -> dict[str, float]:
        ms = self._update_ms
        return {"memory_update_ms_median": round(statistics.median(ms), 2) if ms else 0.0}

    def snapshot(self) -> list[dict[str, Any]]:
        """The objects as boxes with no role and no activeness: the map has no hierarchy and never forgets."""
        def xyz(v):
            return [round(float(x), 3) for x in v]

        return [{"id": int(o.id), "category": o.label, "role": None, "position": xyz(o.centroid),
                 "bbox_min": xyz(o.bbox_min), "bbox_max": xyz(o.bbox_max), "activeness": None, "parent": None}
                for o in self.objects]


class ConceptGraphsSearch(Search):
    """One target: the map's objects by cosine to the query (docstring, 6), each offered once; then None."""

    def __init__(self, cg: ConceptGraphs, category: str, *, kind: str = "object", source: str | None = None,
                 near: str | None = None):
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        self.cg, self.category, self.kind, self.source, self.near = cg, category, kind, source, near
        self.query = _unit(cg.encoder.encode([label_text(category)])[0])
        use_near = kind == "carrier" and near is not None and cg.config.use_near
        self.near_query = _unit(cg.encoder.encode([label_text(near)])[0]) if use_near else None
        self.visited: set[int] = set()
        self.attempts: list[dict[str, Any]] = []
        self.done = False

    def next(self) -> Candidate | None:
        if self.done:
            return None
        excl = self.visited | {self.cg.resolve(i) for i in self.visited}
        ranked = self.cg.query(self.query, exclude=excl)
        if not ranked:
            return None
        if self.near_query is not None:
            ranked = self._near_first(ranked)
        o, s = ranked[0]
        return Candidate(kind=self.kind, node_id=o.id, label=o.label, position=o.centroid,
                         bbox_min=o.bbox_min.copy(), bbox_max=o.bbox_max.copy(), score=s, stage="semantic", sim=s)

    def _near_first(self, ranked: list[tuple[MapObject, float]]) -> list[tuple[MapObject, float]]:
        """The near-ties of the best, nearest the landmark first (docstring, 7); unchanged without a landmark."""
        cfg = self.cg.config
        marks = [o.centroid[:2] for o, s in self.cg.query(self.near_query) if s >= cfg.near_min_sim]
        if not marks:
            return ranked
        m = np.array(marks)
        best = ranked[0][1]
        ties = [t for t in ranked if t[1] >= best - cfg.near_tie]
        ties.sort(key=lambda t: (float(np.min(np.linalg.norm(m - t[0].centroid[:2], axis=1))), t[0].id))
        return ties + [t for t in ranked if t[1] < best - cfg.near_tie]

    def report(self, candidate: Candidate, found: bool) -> None:
        if self.done:
            raise RuntimeError("the search is over (the target was found)")
        self.visited.add(int(candidate.node_id))
        self.attempts.append(candidate.attempt(found))
        self.done = bool(found)

    def record(self) -> dict[str, Any]:
        return {"target": self.category, "source": self.source, "near": self.near,
                "attempts": [dict(a) for a in self.attempts], "found": self.done,
                "relocation_started": False, "relocation_found": False}


class ConceptGraphsLive(ConceptGraphs):
    """ConceptGraphs mapping every frame of every phase (docstring, 8): ``map_during_execution`` defaults to true."""

    name = "conceptgraphs-live"

    def __init__(self, encoder, params: dict[str, Any] | None = None):
        super().__init__(encoder, {"map_during_execution": True, **(params or {})})

