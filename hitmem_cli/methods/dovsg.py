"""DovSG as a baseline (BJHYZJ/DovSG; REFERENCE.md section 4), on our perception.

Kept from the public code
-------------------------
* An object map on a voxel grid built from the pre-exploration (``InstanceProcess.get_instances``): each object is a
  set of voxels plus a visual feature, a text feature, its labels and its detection count. A detection is
  associated with the map object of the highest score 0.5 spatial overlap + 0.4 visual cosine + 0.1 text cosine
  when that score is >= 0.75, else it starts a new object; spatial overlap = the fraction of the detection's voxels
  that are the object's voxels, computed only where the 3-D boxes intersect (``compute_overlap_matrix_2set``).
  Merging a detection: voxel union, detection-count-weighted mean features. After the exploration, objects are
  merged when overlap > 0.9, visual > 0.95 and text > 0.9 (REFERENCE.md; the version of ``merge_overlap_objects``
  we read has these tests commented out in favour of the association score > 0.8), and objects seen fewer than 3
  times (or with fewer than 10 voxels) are dropped; after an update the count floor is 2
  (``obj_min_detections=2``).
  Detections kept (``filter_gsam2_obs``): mask >= 25 pixels, mask <= 30% of the image, confidence >= 0.25.
* A rule-based scene graph (``SceneGraphProcesser.build_scene_graph``): an object whose lowest point is below
  0.15 m stands on the floor; otherwise its parent is, among the objects whose lowest point is lower and whose
  footprint covers more than 60% of its own, the one with the smallest height gap ("on"); "in" when more than 95%
  of its points lie inside the parent.
* Query (``InstanceLocalizer.localize_AonB``): "A on B" takes the top-3 objects for A and the top-5 for B by
  cosine to the query features and returns the A whose centre is nearest any B's centre; plain "A" returns the best
  A.
* Local refresh where it goes to act, and after manipulation. The public loop (``dovsg/controller.py``,
  ``Controller.run_tasks``) takes fresh views with ``get_align_observations`` after every step: the views taken on
  arrival after "Go to" are what ``pick_up`` / ``place`` ground the manipulation on, and ``update_scene`` runs on
  the views after "Pick up" / "Place" (the paper: memory "is refreshed only before manipulation actions, without
  continuous updating during navigation"). Here the arrival views are the last ``arrival_frames`` = 5 execution
  frames before the controller reports a visited candidate (the approach's end and the looks at the place: the
  search's ``report`` is where "Go to" ends), applied as an update window when the visit is reported, so a ghost
  there is deleted and an object moved nearby enters the map before the next candidate is chosen; the
  manipulation frames update it too (below). Frames of the walk before that are not used.
* The update (``Controller.update_scene``): the new views' depth is compared with every
  stored voxel projected into them; a voxel whose depth is smaller than the image's by more than the tolerance
  (the camera sees through where it was) is deleted, an object that lost more than 50% of its voxels is deleted,
  the new views' detections are associated, merged and filtered like the exploration's. Frames outside these
  update windows are not used. No search for lost objects: after a failed look, the next object of the (stale)
  map, then nothing.

Adapted, and why
----------------
1. Voxel 0.025 m instead of 0.01 m: perception hands out points voxel-downsampled at 2.5 cm, and 1 cm voxels would
   multiply the per-frame set operations by ~15 for no information. The deletion tolerance follows the voxel:
   theirs is ``resolution * 2`` = 0.02 m, ours 2 x 0.025 = ``depth_tol_m`` 0.05 m.
2. Features: "visual" = the detection's embedding (its perceived label's text embedding plus perception's noise),
   "text" = the clean embedding of the perceived label; both come from labels under our perception, so they differ
   only by the noise. Query features: the embedding of "a photo of a {label}".
3. A similarity floor: their localizer takes the argmax with no floor; we keep only objects with cosine >=
   ``min_sim`` = 0.70 (furniture: ``carrier_min_sim`` = 0.93), the same MiniLM calibration as HitMem's and DynaMem's
   (unrelated labels: median 0.41, 99th percentile 0.63; look-alikes perception confuses pass), so a missing target
   gives no candidate instead of the most similar unrelated object. The same floor applies to B.
4. Update window and the deletion test. DovSG re-observes with a few wrist-camera views after Pick up / Place;
   ours are the "manipulate" frames (the frame right after PickupObject / PutObject / OpenObject / CloseObject) and
   the ``update_frames`` = 5 "execute" frames after the last one. Deletions are applied frame by frame, and an
   object's lost share is counted against its voxel count when the window first touched it (their batch test over
   all new views at once); the window's merge and count filter run when it closes. Their test compares each voxel
   with the nearest stored voxel on its pixel (a z-buffer of the map); we compare each voxel with the depth image
   (their commented-out per-voxel variant: with 2.5 cm voxels several voxels share a pixel, and the z-buffer form
   deletes voxels hidden behind a surface that is seen), taking the nearest valid depth within
   ``lateral_tol_m`` = 0.05 m (2 voxels, as a pixel window at the voxel's depth) of its pixel: our voxel centres
   carry 1-2 cm of depth noise across the view, and without the window a static salt shaker loses about half its
   voxels to its own silhouette in one view (measured over a kitchen exploration: up to 54% of a small static
   object per view at 0 m, at most 5% with the window). The colour test is dropped (our voxels carry no colour).
5. Footprints: the convex hull of the object's voxel centres in xy instead of an alpha shape (alpha 1 m hulls of
   furniture are nearly convex), coverage measured as the share of the object's xy voxel columns inside the
   parent's hull; "inside" uses the parent's voxel box shrunk by one voxel, so that a flat object lying on a top
   (within a voxel of it) is "on" it (their Delaunay hull test, which they apply only to parents with part-level
   handles; we have no parts). No DBSCAN denoising: masks come from clean segmentation.
6. Furniture lookups (``kind="carrier"``): the same localizer with A = the furniture and B = the landmark the
   instruction names (``near``), so "the side table next to the bed" is DovSG's "A on B" query. ``source`` is B for
   objects.

Known limit of the re-expression: the frame right after a PickupObject often sees the object's old place behind the
object now in the hand, whose pixels the controller masks out, so the picked object's old entry may survive the
update (DovSG's wrist views are taken after the arm has moved away). The entry of the placed object is created from
the frames after the PutObject.

Imports: numpy, scipy, ``hitmem_cli.memory.fusion`` (the box test), ``hitmem_cli.perception`` (types, label
phrasing), ``hitmem_cli.methods`` (the shared helpers of ``dynamem``); never ``hitmem_cli.sim``.
"""

from __future__ import annotations

import statistics
import time
from collections import Counter, deque
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import ndimage
from scipy.spatial import ConvexHull, QhullError

from hitmem_cli.memory.fusion import in_box
from hitmem_cli.methods.base import MemoryMethod, Search, config_from_params
from hitmem_cli.methods.dynamem import project_to_image
from hitmem_cli.methods.retrieval import Candidate
from hitmem_cli.perception.embeddings import label_text
from hitmem_cli.perception.types import Detection, Percept

_OFF = 1 << 20  # voxel index offset: 21 bits per axis
_MASK = (1 << 21) - 1
_COUNTS = ("frames_explore", "frames_update", "frames_arrival", "frames_ignored", "updates", "objects_merged",
           "objects_filtered", "objects_deleted", "voxels_deleted")
_WINDOWS = np.array([0, 1, 2, 4, 8, 16])  # half-sizes (pixels) of the min-filtered depth copies


def _keys(points: np.ndarray, voxel_m: float) -> np.ndarray:
    """Sorted unique voxel keys of world points (N, 3)."""
    ijk = np.floor(np.asarray(points, np.float64).reshape(-1, 3) / voxel_m).astype(np.int64) + _OFF
    ijk = np.clip(ijk, 0, _MASK)
    return np.unique((ijk[:, 0] << 42) | (ijk[:, 1] << 21) | ijk[:, 2])


def _ijk(keys: np.ndarray) -> np.ndarray:
    return np.stack([(keys >> 42) & _MASK, (keys >> 21) & _MASK, keys & _MASK], axis=1) - _OFF


def _member(keys: np.ndarray, sorted_keys: np.ndarray) -> np.ndarray:
    """(N,) bool: which ``keys`` are in the sorted array ``sorted_keys``."""
    if len(sorted_keys) == 0:
        return np.zeros(len(keys), bool)
    i = np.minimum(np.searchsorted(sorted_keys, keys), len(sorted_keys) - 1)
    return sorted_keys[i] == keys


def _unit(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, np.float64)
    return v / max(float(np.linalg.norm(v)), 1e-12)


class MapObject:
    """One object of the map: sorted voxel keys, unit visual and text features, detection count, labels."""

    def __init__(self, oid: int, keys: np.ndarray, feature: np.ndarray, text: np.ndarray, label: str, voxel_m: float,
                 min_detections: int):
        self.id = oid
        self.voxel_m = voxel_m
        self.feature, self.text = _unit(feature), _unit(text)
        self.n_det = 1
        self.labels: Counter[str] = Counter({label: 1})
        self.min_detections = min_detections
        self.set_keys(keys)

    def set_keys(self, keys: np.ndarray) -> None:
        self.keys = keys
        ijk = _ijk(keys)
        self.centres = (ijk + 0.5) * self.voxel_m  # (N, 3) voxel centres, world frame
        if len(keys):
            self.lo = ijk.min(axis=0) * self.voxel_m
            self.hi = (ijk.max(axis=0) + 1) * self.voxel_m
        else:
            self.lo = self.hi = np.zeros(3)

    @property
    def label(self) -> str:
        """The most frequent perceived label (ties: alphabetical)."""
        return min(self.labels.items(), key=lambda kv: (-kv[1], kv[0]))[0]

    def add_keys(self, keys: np.ndarray) -> None:
        """Voxel union with sorted unique ``keys`` (inserted in place: the stored ones never move relative to each
        other, and their centres stay aligned)."""
        new = keys[~_member(keys, self.keys)]
        if len(new) == 0:
            return
        at = np.searchsorted(self.keys, new)
        ijk = _ijk(new)
        self.keys = np.insert(self.keys, at, new)
        self.centres = np.insert(self.centres, at, (ijk + 0.5) * self.voxel_m, axis=0)
        lo, hi = ijk.min(axis=0) * self.voxel_m, (ijk.max(axis=0) + 1) * self.voxel_m
        if len(self.keys) > len(new):
            lo, hi = np.minimum(self.lo, lo), np.maximum(self.hi, hi)
        self.lo, self.hi = lo, hi

    def absorb(self, keys: np.ndarray, feature: np.ndarray, text: np.ndarray, n: int, labels: Counter) -> None:
        """Merge another detection (n = 1) or object: voxel union, count-weighted mean features."""
        self.add_keys(keys)
        self.feature = _unit(self.n_det * self.feature + n * np.asarray(feature, np.float64))
        self.text = _unit(self.n_det * self.text + n * np.asarray(text, np.float64))
        self.n_det += n
        self.labels.update(labels)


@dataclass(frozen=True)
class DovSGConfig:
    """DovSG's knobs (``--set name=value``); the module docstring gives the reasons."""

    voxel_m: float = 0.025  # public code: 0.01 (adaptation 1)
    spatial_weight: float = 0.5
    visual_weight: float = 0.4
    text_weight: float = 0.1
    sim_threshold: float = 0.75  # association: accept the best object at or above this score
    merge_overlap: float = 0.9  # object merge: overlap >, visual >, text >
    merge_visual: float = 0.95
    merge_text: float = 0.9
    min_detections: int = 3  # objects of the exploration need this many detections
    min_detections_update: int = 2  # objects started in an update window
    min_voxels: int = 10  # public code: min_points_threshold
    min_pixels: int = 25  # detection filters (filter_gsam2_obs)
    max_mask_fraction: float = 0.3
    min_score: float = 0.25
    depth_tol_m: float = 0.05  # update: delete a voxel the camera sees through by more than this (2 voxels)
    lateral_tol_m: float = 0.05  # update: ... over the whole window of this half-size around its pixel
    delete_rate: float = 0.5  # update: delete an object that lost more than this share of its voxels
    update_frames: int = 5  # "execute" frames after a manipulation that still update the map
    arrival_frames: int = 5  # the frames before a visit is reported that refresh the map there (0: off)
    top_k_a: int = 3  # "A on B": top-k for A and for B
    top_k_b: int = 5
    min_sim: float = 0.7  # similarity floor for A and B (adaptation 3)
    carrier_min_sim: float = 0.93
    floor_z_m: float = 0.15  # scene graph: lowest point below this stands on the floor
    on_overlap: float = 0.6  # scene graph: footprint coverage for "on"
    inside_fraction: float = 0.95  # scene graph: share of points inside the parent for "in"

    def __post_init__(self):
        if not self.voxel_m > 0 or not self.depth_tol_m > 0:
            raise ValueError("voxel_m and depth_tol_m must be > 0")
        if min(self.min_detections, self.min_detections_update, self.top_k_a, self.top_k_b) < 1:
            raise ValueError("min_detections, min_detections_update, top_k_a and top_k_b must be >= 1")
        if self.update_frames < 0 or self.arrival_frames < 0:
            raise ValueError("update_frames and arrival_frames must be >= 0")


class DovSG(MemoryMethod):
    """DovSG: an object map from the pre-exploration, updated locally where it arrives to act and after acting."""

    name = "dovsg"

    def __init__(self, encoder, params: dict[str, Any] | None = None):
        self.encoder = encoder
        self.config = config_from_params(DovSGConfig, params, self.name)
        self.objects: dict[int, MapObject] = {}
        self._next_id = 1
        self._explored = False  # the exploration map has been finalised (merge + count filter)
        self._window = 0  # "execute" frames left in the current update window
        self._in_window = False
        self._base: dict[int, int] = {}  # voxel count of an object when the window first touched it
        self._lost: dict[int, int] = {}  # voxels it lost in this window
        self.counts = Counter()  # frames used / ignored, voxels and objects deleted, updates
        self._text_cache: dict[str, np.ndarray] = {}
        self._ms: list[float] = []
        self._graph: dict[int, tuple[str, int | None]] | None = None
        self._arrival: deque[Percept] = deque(maxlen=self.config.arrival_frames)  # the latest unused frames

    # ---- per frame -------------------------------------------------------------------------------------------

    def observe(self, percept: Percept, phase: str) -> None:
        t0 = time.perf_counter()
        if phase == "explore":
            self._integrate(percept, self.config.min_detections)
            self.counts["frames_explore"] += 1
        else:
            self.finish_exploration()
            if phase == "manipulate":
                self._arrival.clear()
                self._in_window, self._window = True, self.config.update_frames
                self._update(percept)
            elif self._in_window and self._window > 0:
                self._window -= 1
                self._update(percept)
                if self._window == 0:
                    self._close_window()
            else:
                if self._arrival.maxlen:
                    self._arrival.append(percept)  # used if a visit is reported before it drops out
                self.counts["frames_ignored"] += 1
                return
        self._ms.append((time.perf_counter() - t0) * 1000.0)

    def refresh_at_arrival(self) -> None:
        """The arrival views (docstring): the latest frames not used yet update the map as one window."""
        if self._in_window or not self._arrival:
            return
        t0 = time.perf_counter()
        self.finish_exploration()
        for percept in self._arrival:
            self.counts["frames_ignored"] -= 1
            self.counts["frames_arrival"] += 1
            self._update(percept)
        self._arrival.clear()
        self._close_window()
        self._ms.append((time.perf_counter() - t0) * 1000.0)

    def finish_exploration(self) -> None:
        """The end of the pre-exploration: merge and filter the map (idempotent)."""
        if not self._explored:
            self._explored = True
            self._merge_and_filter()

    def _update(self, percept: Percept) -> None:
        self.counts["frames_update"] += 1
        if percept.depth is not None and percept.intrinsics is not None:
            self._delete_seen_through(percept)
        self._integrate(percept, self.config.min_detections_update)

    def _close_window(self) -> None:
        self._in_window = False
        self._base.clear()
        self._lost.clear()
        self.counts["updates"] += 1
        self._merge_and_filter()

    def _text(self, label: str) -> np.ndarray:
        v = self._text_cache.get(label)
        if v is None:
            v = self._text_cache[label] = _unit(self.encoder.encode([label_text(label)])[0])
        return v

    def _keep(self, det: Detection, image_px: int) -> bool:
        cfg = self.config
        return (det.pixels >= cfg.min_pixels and det.pixels <= cfg.max_mask_fraction * image_px
                and det.score >= cfg.min_score and len(det.points) > 0)

    def _integrate(self, percept: Percept, min_detections: int) -> None:
        """Associate this frame's detections with the map (scores computed once per frame, as theirs)."""
        cfg = self.config
        image_px = int(np.prod(percept.depth.shape)) if percept.depth is not None else 400 * 400
        dets = [d for d in percept.detections if self._keep(d, image_px)]
        if not dets:
            return
        self._graph = None
        items = []
        for d in dets:
            keys = _keys(d.points, cfg.voxel_m)
            ijk = _ijk(keys)
            lo, hi = ijk.min(axis=0) * cfg.voxel_m, (ijk.max(axis=0) + 1) * cfg.voxel_m  # voxel bounds, as objects
            items.append((keys, lo, hi, _unit(d.embedding), self._text(d.label), d.label))
        objs = list(self.objects.values())
        best: list[int | None] = [None] * len(items)
        if objs:
            lo = np.stack([o.lo for o in objs])
            hi = np.stack([o.hi for o in objs])
            F = np.stack([o.feature for o in objs])
            T = np.stack([o.text for o in objs])
            for n, (keys, dlo, dhi, vis, txt, _) in enumerate(items):
                inter = np.all(np.minimum(hi, dhi) - np.maximum(lo, dlo) > 0, axis=1)
                cand = np.flatnonzero(inter)
                if len(cand) == 0:
                    continue
                spatial = np.array([_member(keys, objs[j].keys).mean() for j in cand])
                score = (cfg.spatial_weight * spatial + cfg.visual_weight * (F[cand] @ vis)
                         + cfg.text_weight * (T[cand] @ txt))
                k = int(np.argmax(score))  # first max: the oldest object among ties
                if score[k] >= cfg.sim_threshold:
                    best[n] = objs[cand[k]].id
        for (keys, _, _, vis, txt, label), oid in zip(items, best, strict=True):
            if oid is not None and oid in self.objects:
                self.objects[oid].absorb(keys, vis, txt, 1, Counter({label: 1}))
            else:
                self.objects[self._next_id] = MapObject(self._next_id, keys, vis, txt, label, cfg.voxel_m,
                                                        min_detections)
                self._next_id += 1

    def _merge_and_filter(self) -> None:
        """merge_objects (overlap > 0.9, visual > 0.95, text > 0.9) then filter_objects (counts, voxels)."""
        cfg = self.config
        self._graph = None
        objs = [o for o in self.objects.values() if len(o.keys)]
        pairs = []
        if len(objs) > 1:
            lo = np.stack([o.lo for o in objs])
            hi = np.stack([o.hi for o in objs])
            meet = np.all(np.minimum(hi[:, None], hi[None]) - np.maximum(lo[:, None], lo[None]) > 0, axis=2)
            np.fill_diagonal(meet, False)
            for i, j in np.argwhere(meet):
                a, b = objs[i], objs[j]
                ratio = float(_member(a.keys, b.keys).mean())
                if ratio > cfg.merge_overlap:
                    pairs.append((ratio, a.id, b.id))
        pairs.sort(key=lambda t: (-t[0], t[1], t[2]))
        for _, i, j in pairs:
            a, b = self.objects.get(i), self.objects.get(j)
            if a is None or b is None:
                continue
            if float(a.feature @ b.feature) > cfg.merge_visual and float(a.text @ b.text) > cfg.merge_text:
                b.absorb(a.keys, a.feature, a.text, a.n_det, a.labels)
                del self.objects[i]
                self.counts["objects_merged"] += 1
        for oid in [o.id for o in self.objects.values()
                    if o.n_det < o.min_detections or len(o.keys) < cfg.min_voxels]:
            del self.objects[oid]
            self.counts["objects_filtered"] += 1

    def _delete_seen_through(self, percept: Percept) -> None:
        """find_need_to_delete_indexes + update_instance_objects, per voxel (adaptations 1, 4)."""
        cfg = self.config
        objs = [o for o in self.objects.values() if len(o.keys)]
        if not objs:
            return
        objs = [objs[i] for i in np.flatnonzero(self._in_view(objs, percept))]
        if not objs:
            return
        P = np.concatenate([o.centres for o in objs])
        owner = np.repeat(np.arange(len(objs)), [len(o.keys) for o in objs])
        u, v, d, ok = project_to_image(P, percept)
        depth = np.asarray(percept.depth, np.float64)
        valid = ok & (depth[v, u] > 0.0)
        # the nearest valid depth within +-lateral_tol_m of the voxel's pixel (window size by depth, from a few
        # min-filtered copies): our voxel centres carry ~1-2 cm of lateral depth noise, and without the window a
        # static salt shaker loses half its voxels to the silhouette in one view
        far = np.where(depth > 0.0, depth, np.inf)
        f = float(np.asarray(percept.intrinsics, np.float64)[0, 0])
        need = np.ceil(f * cfg.lateral_tol_m / np.maximum(d, 0.05))
        level = np.minimum(np.searchsorted(_WINDOWS, need), len(_WINDOWS) - 1)
        nearest = np.full(len(P), np.inf)
        for n in np.unique(level[valid]):
            sel = valid & (level == n)
            r = int(_WINDOWS[n])
            img = far if r == 0 else ndimage.minimum_filter(far, size=2 * r + 1, mode="nearest")
            nearest[sel] = img[v[sel], u[sel]]
        gone = valid & (nearest - d > cfg.depth_tol_m)
        if not gone.any():
            return
        self._graph = None
        lost = np.bincount(owner[gone], minlength=len(objs))
        for n in np.flatnonzero(lost):
            o = objs[n]
            base = self._base.setdefault(o.id, len(o.keys))
            self._lost[o.id] = self._lost.get(o.id, 0) + int(lost[n])
            self.counts["voxels_deleted"] += int(lost[n])
            if self._lost[o.id] > cfg.delete_rate * base:
                del self.objects[o.id]
                self.counts["objects_deleted"] += 1
            else:
                o.set_keys(o.keys[~gone[owner == n]])

    @staticmethod
    def _in_view(objs: list[MapObject], percept: Percept) -> np.ndarray:
        """(N,) bool: the object's box may be in the image (conservative frustum test on its 8 corners)."""
        lo = np.stack([o.lo for o in objs])
        hi = np.stack([o.hi for o in objs])
        corners = np.stack([np.where(np.array(b, bool), hi, lo) for b in np.ndindex(2, 2, 2)], axis=1)  # (N, 8, 3)
        R = np.asarray(percept.cam_rot, np.float64)
        q = (corners - np.asarray(percept.cam_pos, np.float64)) @ R
        d = -q[..., 2]
        K = np.asarray(percept.intrinsics, np.float64)
        h, w = percept.depth.shape
        front = d > 0.01
        dd = np.where(front, d, 1.0)
        x = K[0, 0] * q[..., 0] / dd + K[0, 2]
        y = K[1, 2] - K[1, 1] * q[..., 1] / dd
        straddle = front.any(axis=1) & ~front.all(axis=1)  # partly behind the camera: keep
        inside = (x.max(axis=1) >= 0) & (x.min(axis=1) < w) & (y.max(axis=1) >= 0) & (y.min(axis=1) < h)
        return straddle | (front.all(axis=1) & inside)

    # ---- queries ---------------------------------------------------------------------------------------------

    def counted(self) -> list[MapObject]:
        """The objects that count (enough detections), by id."""
        return [o for o in self.objects.values() if o.n_det >= o.min_detections and len(o.keys)]

    def ranked(self, category: str, *, near: str | None = None, kind: str = "object",
               exclude: set[int] = frozenset()) -> list[tuple[MapObject, float]]:
        """localize_AonB as a list: the A objects (cosine >= the floor) best first; with ``near`` (B), the top-k A
        ordered by the distance of their centre to the nearest centre of the top-k B, then the other A by
        cosine. Excluded ids are left out after ranking."""
        cfg = self.config
        self.finish_exploration()
        objs = self.counted()
        if not objs:
            return []
        F = np.stack([o.feature for o in objs])
        qa = _unit(self.encoder.encode([label_text(category)])[0])
        sa = F @ qa
        floor = cfg.carrier_min_sim if kind == "carrier" else cfg.min_sim
        order = [i for i in sorted(range(len(objs)), key=lambda i: (-sa[i], objs[i].id)) if sa[i] >= floor]
        if near:
            sb = F @ _unit(self.encoder.encode([label_text(near)])[0])
            b_idx = [i for i in sorted(range(len(objs)), key=lambda i: (-sb[i], objs[i].id))
                     if sb[i] >= cfg.min_sim][: cfg.top_k_b]
            top = order[: cfg.top_k_a]
            if b_idx and top:
                ca = np.stack([objs[i].centres.mean(axis=0) for i in top])
                cb = np.stack([objs[i].centres.mean(axis=0) for i in b_idx])
                gap = np.min(np.linalg.norm(ca[:, None] - cb[None], axis=2), axis=1)
                top = [top[k] for k in np.lexsort((np.arange(len(top)), np.round(gap, 9)))]
                order = top + order[cfg.top_k_a:]
        return [(objs[i], float(sa[i])) for i in order if objs[i].id not in exclude]

    def search(self, category: str, *, kind: str = "object", source: str | None = None,
               near: str | None = None) -> Search:
        kind = "carrier" if kind == "carrier" else "object"
        return DovSGSearch(self, category, kind=kind, near=near if kind == "carrier" else source)

    # ---- the scene graph -----------------------------------------------------------------------------------------

    def scene_graph(self) -> dict[int, tuple[str, int | None]]:
        """Object id -> (relation, parent id): ("on", None) is the floor; "on" / "in" another object."""
        if self._graph is not None:
            return self._graph
        cfg = self.config
        objs = self.counted()
        info = {}
        for o in objs:
            c = o.centres
            cols = np.unique(np.floor(c[:, :2] / cfg.voxel_m).astype(np.int64), axis=0)
            info[o.id] = (c, float(c[:, 2].min() - cfg.voxel_m / 2), (cols + 0.5) * cfg.voxel_m)
        hulls: dict[int, np.ndarray | None] = {}

        def hull(o: MapObject) -> np.ndarray | None:
            """The half-planes (a, b, c: a x + b y + c <= 0 inside) of the convex hull of o's xy columns."""
            if o.id not in hulls:
                try:
                    hulls[o.id] = ConvexHull(info[o.id][2]).equations
                except (QhullError, ValueError):
                    hulls[o.id] = None
            return hulls[o.id]

        graph: dict[int, tuple[str, int | None]] = {}
        for o in sorted(objs, key=lambda x: (info[x.id][1], x.id)):
            pts, low, cols = info[o.id]
            if low < cfg.floor_z_m:
                graph[o.id] = ("on", None)
                continue
            below = []
            for b in objs:
                if b is o or info[b.id][1] >= low:
                    continue
                if np.any(o.hi[:2] <= b.lo[:2]) or np.any(o.lo[:2] >= b.hi[:2]):
                    continue
                h = hull(b)
                cover = float(np.all(cols @ h[:, :2].T + h[:, 2] <= 1e-9, axis=1).mean()) if h is not None else 0.0
                if cover > cfg.on_overlap:
                    below.append((low - info[b.id][1], b.id, b))
            if not below:
                graph[o.id] = ("on", None)
                continue
            _, pid, parent = min(below, key=lambda t: (t[0], t[1]))
            v = cfg.voxel_m  # the box shrunk by a voxel: a plate lying on a table top is not "in" the table
            inside = in_box(pts, parent.lo + v, parent.hi - v).mean()
            graph[o.id] = ("in" if inside > cfg.inside_fraction else "on", pid)
        self._graph = graph
        return graph

    def stats(self) -> dict[str, Any]:
        """memory_nodes = objects that count; their voxels; scene-graph relations; frame and deletion counts."""
        counted = self.counted()
        rel = Counter(r if p is not None else "floor" for r, p in self.scene_graph().values())
        return {"memory_nodes": len(counted), "memory_objects": len(counted),
                "memory_voxels": int(sum(len(o.keys) for o in counted)),
                "graph_on": rel.get("on", 0), "graph_in": rel.get("in", 0), "graph_floor": rel.get("floor", 0),
                **{k: int(self.counts.get(k, 0)) for k in _COUNTS}}

    def timing(self) -> dict[str, float]:
        ms = self._ms
        return {"memory_update_ms_median": round(statistics.median(ms), 2) if ms else 0.0}


class DovSGSearch(Search):
    """One target: the map's candidates in localizer order, re-read on every call; no lost-object search."""

    def __init__(self, method: DovSG, category: str, *, kind: str = "object", near: str | None = None):
        self.method, self.category, self.kind, self.near = method, category, kind, near
        self.tried: set[int] = set()
        self.attempts: list[dict[str, Any]] = []
        self.done = False

    def next(self) -> Candidate | None:
        if self.done:
            return None
        ranked = self.method.ranked(self.category, near=self.near, kind=self.kind, exclude=self.tried)
        if not ranked:
            return None
        o, sim = ranked[0]
        c = o.centres
        return Candidate(kind=self.kind, node_id=o.id, label=o.label, position=c.mean(axis=0), bbox_min=o.lo.copy(),
                         bbox_max=o.hi.copy(), score=sim, stage="semantic", sim=sim)

    def report(self, candidate: Candidate, found: bool) -> None:
        if self.done:
            raise RuntimeError("the search is over (the target was found)")
        self.method.refresh_at_arrival()  # where "Go to" ends: the views there update the local map
        self.attempts.append(candidate.attempt(found))
        self.tried.add(int(candidate.node_id))
        self.done = bool(found)

    def record(self) -> dict[str, Any]:
        return {"target": self.category, "kind": self.kind, "near": self.near,
                "attempts": [dict(a) for a in self.attempts], "found": self.done,
                "relocation_started": False, "relocation_found": False}
