"""Frame -> Percept: masks, boxes, world-frame point clouds, perceived labels and embeddings, agent sightings.

The segmentation image is our Grounded-SAM stand-in: it is read only to cut instance masks; its indices never
leave this module (a ``Detection`` has no id field, masks are bool, labels are category names). Per instance:

1. skip structure (Wall, Floor, Ceiling) and the ego's own body (Robot); "Human" instances become
   ``AgentSighting``s (below); ConceptGraphs' 2-D filters: mask >= ``noise.min_pixels`` pixels and (objects)
   <= ``MAX_MASK_FRACTION`` of the image. Pixel counts come from one ``np.bincount`` over the image;
2. depth noise on every candidate pixel (``NoiseConfig.noisy_depth``), depth 0 (no hit) and beyond
   ``max_depth_m`` dropped, and back-projection of all candidate pixels at once
   (``world = cam_pos + cam_rot @ [(u+0.5-cx) d/fx, -(v+0.5-cy) d/fy, -d]``);
3. ONE sort of the candidate pixels by a (instance, voxel) key: instances come out contiguous (bbox by
   ``reduceat``, masks by index, ``distance_m`` = lower median of the measured depths) and so do voxels (each
   voxel's point = the mean of its points, as open3d's ``voxel_down_sample``, per instance). No Python loop over
   pixels; the only per-instance Python work is building the outputs;
4. the detection model (``NoiseConfig.detection_probability``: size, distance, slenderness) -> kept or missed;
   ``score`` is that probability (1.0 under ``NoiseConfig.none()``); then ConceptGraphs' >= ``min_points``
   filter, counted as its public code counts it: on the raw back-projected points with a valid depth, before
   downsampling (``gobs_to_detection_list``), and a floor of ``min_voxels`` downsampled points (a 2 cm watch
   seen from 2 m has about 30 valid pixels but 4 voxels; a floor of 16 voxels would make it invisible);
5. perceived label (look-alike confusion), embedding = encoder vector of ``label_text(label)`` plus the seeded
   perturbation, re-normalised. Output arrays are read-only (points are views of one per-frame buffer).

Speed (this 2-core CPU, 400x400 kitchen frame, 20 detections + 1 person, 55k candidate pixels): about 5 ms with
``NoiseConfig.none()`` and 7 ms with the default noise when the machine is quiet (the first frame also pays for
encoding labels it has not seen).

External agent: each "Human" mask of at least ``min_pixels`` with a valid depth gives a sighting at the ground point
below its points: the median x, y of its voxel points pushed ``AGENT_RADIUS_M`` further along the horizontal
viewing direction (the visible points lie on the near surface of the body), z = ``GROUND_Z`` (the floor plane of
the world frame). Position noise and dropout come from the noise config. The detection model applies to objects
only; agent tracking loss is modelled by ``agent_dropout``.

Randomness: one ``numpy.random.Generator`` per observer, consumed in a fixed order per frame (depth noise,
detection draws, label draws, embedding noise, agent draws), so a stream of frames gives the same percepts for the
same seed.
"""

from __future__ import annotations

import numpy as np

from .embeddings import TextEncoder, get_encoder, label_text
from .noise import NoiseConfig
from .types import AgentSighting, Detection, Frame, Percept

SKIP_CATEGORIES = frozenset({"Wall", "Floor", "Ceiling", "Robot"})
AGENT_CATEGORIES = frozenset({"Human"})
MAX_MASK_FRACTION = 0.5  # ConceptGraphs drops masks covering more than half the image
AGENT_RADIUS_M = 0.10  # median visible surface point -> body axis of the human proxy (0.5 x 0.3 m)
GROUND_Z = 0.0  # floor plane of the world frame

_SKIP, _OBJECT, _AGENT = 0, 1, 2
_KEY_LIMIT = 1 << 62  # mixed-radix voxel keys must stay below this (else a lexsort fallback)


class Observer:
    """Turns frames into percepts (see the module docstring). Deterministic for a given rng seed and frame stream."""

    def __init__(self, noise: NoiseConfig = NoiseConfig.default(), *, encoder: TextEncoder | None = None,  # noqa: B008
                 rng: np.random.Generator | None = None, voxel_m: float = 0.025, max_depth_m: float = 6.0,
                 min_points: int = 16, min_voxels: int = 3):
        if not (voxel_m > 0 and max_depth_m > 0 and min_points >= 1 and min_voxels >= 1):
            raise ValueError("voxel_m and max_depth_m must be > 0, min_points and min_voxels >= 1")
        self.noise = noise
        self._encoder = encoder
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.voxel_m = float(voxel_m)
        self.max_depth_m = float(max_depth_m)
        self.min_points = int(min_points)
        self.min_voxels = int(min_voxels)
        self._kinds_cache: dict[tuple[str, ...], np.ndarray] = {}
        self._rays_cache: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}
        self._emb_cache: dict[str, np.ndarray] = {}

    @property
    def encoder(self) -> TextEncoder:
        if self._encoder is None:
            self._encoder = get_encoder()
        return self._encoder

    # ---- helpers ------------------------------------------------------------------------------------------------

    def _kinds(self, labels: tuple[str, ...]) -> np.ndarray:
        """Kind per seg value + 1 (index 0 = background)."""
        k = self._kinds_cache.get(labels)
        if k is None:
            k = np.array([_SKIP] + [_SKIP if lab in SKIP_CATEGORIES else _AGENT if lab in AGENT_CATEGORIES
                                    else _OBJECT for lab in labels], dtype=np.int8)
            self._kinds_cache[labels] = k
        return k

    def _rays(self, h: int, w: int, K: np.ndarray) -> tuple[np.ndarray, ...]:
        """Per flat pixel index: row, column (int32); per column / row: camera-frame ray slope x/d, y/d (z = -1)."""
        key = (h, w, K.tobytes())
        r = self._rays_cache.get(key)
        if r is None:
            fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
            rows, cols = np.divmod(np.arange(h * w, dtype=np.int32), np.int32(w))
            r = (rows, cols, (np.arange(w) + 0.5 - cx) / fx, -(np.arange(h) + 0.5 - cy) / fy)
            self._rays_cache[key] = r
        return r

    def _embeddings(self, labels: list[str]) -> np.ndarray:
        missing = [lab for lab in dict.fromkeys(labels) if lab not in self._emb_cache]
        if missing:
            vecs = self.encoder.encode([label_text(lab) for lab in missing])
            for lab, v in zip(missing, vecs, strict=True):
                self._emb_cache[lab] = np.asarray(v, np.float32)
        return np.stack([self._emb_cache[lab] for lab in labels])

    # ---- the pipeline -------------------------------------------------------------------------------------------

    def observe(self, frame: Frame) -> Percept:
        noise, rng = self.noise, self.rng
        depth = np.asarray(frame.depth)
        h, w = depth.shape
        labels = tuple(frame.labels)
        n_inst = len(labels)
        cam_pos = np.asarray(frame.cam_pos, np.float64).copy()
        cam_rot = np.asarray(frame.cam_rot, np.float64).copy()
        tick = int(frame.tick)
        K = np.asarray(frame.intrinsics, np.float64)
        empty = Percept(tick, cam_pos, cam_rot, (), (), depth, K)

        # 1. instance sizes and the 2-D filters (one bincount over the image)
        kinds = self._kinds(labels)
        seg1 = np.add(np.asarray(frame.seg).ravel(), 1, dtype=np.intp)  # 0 = background
        counts = np.bincount(seg1, minlength=n_inst + 1)
        if len(counts) > n_inst + 1:
            raise ValueError(f"segmentation holds index {len(counts) - 2} but the frame has {n_inst} labels")
        too_big = (counts > MAX_MASK_FRACTION * h * w) & (kinds == _OBJECT)
        cand = (kinds != _SKIP) & (counts >= max(noise.min_pixels, 1)) & ~too_big
        cand[0] = False
        if not cand.any():
            return empty
        inst = np.flatnonzero(cand)  # seg1 value of each group, ascending
        n_grp = len(inst)
        rank = np.zeros(n_inst + 1, np.int64)
        rank[inst] = np.arange(n_grp)
        sizes = counts[inst]
        ends = np.cumsum(sizes)
        starts = ends - sizes

        # 2. measured depth and world points of every candidate pixel (raster order)
        sel = np.flatnonzero(cand[seg1])
        g = rank[seg1[sel]]
        row_of, col_of, slope_x, slope_y = self._rays(h, w, np.asarray(frame.intrinsics, np.float64))
        rows, cols = row_of[sel], col_of[sel]
        d = depth.ravel()[sel].astype(np.float64)
        hit = d > 0
        if noise.has_depth_noise:
            d = np.where(hit, noise.noisy_depth(rng, d), 0.0)
        valid = hit & (d > 0) & (d <= self.max_depth_m)
        d = np.where(valid, d, 0.0)  # invalid pixels collapse onto the camera centre (and are dropped below)
        rx, ry = slope_x[cols], slope_y[rows]
        R = cam_rot
        pts = [cam_pos[a] + d * (R[a, 0] * rx + R[a, 1] * ry - R[a, 2]) for a in range(3)]

        # 3. one sort by (group, voxel): groups contiguous, voxels contiguous, invalid pixels last in their group
        order, vox_group, vox_pts = self._voxel_sort(pts, g, valid, n_grp)
        vox_pts.setflags(write=False)
        idx = sel[order]
        r_s, c_s = rows[order], cols[order]
        v0, v1 = np.minimum.reduceat(r_s, starts), np.maximum.reduceat(r_s, starts) + 1
        u0, u1 = np.minimum.reduceat(c_s, starts), np.maximum.reduceat(c_s, starts) + 1
        thickness = sizes / np.hypot(u1 - u0, v1 - v0)
        n_valid = np.bincount(g[valid], minlength=n_grp)
        d_s = d[order]
        dist = np.full(n_grp, np.inf)
        for k in np.flatnonzero(n_valid):  # lower median of the measured depths
            m = int(n_valid[k])
            dist[k] = float(np.partition(d_s[starts[k]:starts[k] + m], (m - 1) // 2)[(m - 1) // 2])
        n_pts = np.bincount(vox_group, minlength=n_grp)
        pt_end = np.cumsum(n_pts)
        pt_start = pt_end - n_pts

        # 4. detection model (objects only)
        kind_g = kinds[inst]
        is_obj = kind_g == _OBJECT
        p = np.zeros(n_grp)
        p[is_obj] = noise.detection_probability(sizes[is_obj], dist[is_obj], thickness[is_obj])
        p[n_valid == 0] = 0.0
        detected = np.zeros(n_grp, bool)
        detected[is_obj] = noise.sample_detected(rng, p[is_obj])

        # 5. detections: label (confusion), embedding (+ perturbation), mask
        det = np.flatnonzero(detected & (n_valid >= self.min_points) & (n_pts >= self.min_voxels))
        perceived = noise.sample_labels(rng, [labels[inst[k] - 1] for k in det])
        emb = noise.perturb_embeddings(rng, self._embeddings(perceived)) if len(det) else None
        if emb is not None:
            emb.setflags(write=False)
        # centroids of all groups at once: per group a sequential sum of its voxel points, as mean(axis=0) adds rows
        centroids = np.empty((n_grp, 3))
        for a in range(3):
            centroids[:, a] = np.bincount(vox_group, weights=vox_pts[:, a], minlength=n_grp)
        centroids /= np.maximum(n_pts, 1)[:, None]
        centroids.setflags(write=False)
        detections = []
        for j, k in enumerate(det):
            mask = np.zeros(h * w, bool)
            mask[idx[starts[k]:ends[k]]] = True
            mask = mask.reshape(h, w)
            points = vox_pts[pt_start[k]:pt_end[k]]
            centroid = centroids[k]
            mask.setflags(write=False)
            detections.append(Detection(
                label=perceived[j], score=float(p[k]), mask=mask,
                bbox=(int(u0[k]), int(v0[k]), int(u1[k]), int(v1[k])), points=points,
                centroid=centroid, embedding=emb[j], pixels=int(sizes[k]), distance_m=float(dist[k]),
                tick=tick, raw_points=int(n_valid[k])))

        # 6. external-agent sightings: the ground point below the body
        agents = []
        for k in np.flatnonzero((kind_g == _AGENT) & (n_pts > 0)):
            xy = np.median(vox_pts[pt_start[k]:pt_end[k], :2], axis=0)
            ray = xy - cam_pos[:2]
            norm = float(np.hypot(*ray))
            if norm > 1e-6:
                xy = xy + AGENT_RADIUS_M * ray / norm
            pos = noise.agent_observation(rng, np.array([xy[0], xy[1], GROUND_Z]))
            if pos is not None:
                agents.append(AgentSighting(position=pos, tick=tick))

        return Percept(tick, cam_pos, cam_rot, tuple(detections), tuple(agents), depth, K)

    def _voxel_sort(self, pts: list[np.ndarray], g: np.ndarray, valid: np.ndarray, n_grp: int):
        """Sort pixels by (group, voxel) and average each voxel (open3d's voxel_down_sample, per group).

        Returns the pixel order and, per valid voxel, its group and mean point (groups ascending,
        so each group's voxels are contiguous). Pixels that are not ``valid`` get their group's largest key and
        are left out of the voxels.
        """
        inv = 1.0 / self.voxel_m
        vox = []  # voxel coordinates relative to the frame's lowest voxel (>= 0, so truncation is floor)
        for c in pts:
            scaled = c * inv
            scaled -= np.floor(scaled.min())
            vox.append(scaled.astype(np.int64))
        span = [int(v.max()) + 2 for v in vox]  # + 1 code for invalid pixels
        vol = span[0] * span[1] * span[2]
        n = len(g)
        ibits = max(int(n - 1).bit_length(), 1)
        if (n_grp * vol) << ibits < _KEY_LIMIT:
            # mixed-radix (group, x, y, z) key with the pixel index in the low bits: one plain sort gives the
            # order (stable: ties broken by pixel index) and the keys
            key = ((g * span[0] + vox[0]) * span[1] + vox[1]) * span[2] + vox[2]
            bad = np.flatnonzero(~valid)
            key[bad] = g[bad] * vol + (vol - 1)
            packed = np.sort((key << ibits) | np.arange(n, dtype=np.int64))
            order = packed & ((1 << ibits) - 1)
            sk = packed >> ibits
            new = np.empty(n, bool)
            new[0] = True
            np.not_equal(sk[1:], sk[:-1], out=new[1:])
            vstart = np.flatnonzero(new)
            first = sk[vstart]
            vgroup, vvalid = first // vol, (first % vol) != vol - 1
        else:  # enormous spans at tiny voxel sizes: sort by columns instead
            bad = ~valid
            cols = [np.where(bad, 0, v) for v in vox]
            order = np.lexsort((cols[2], cols[1], cols[0], bad, g))
            sk = np.stack([g[order], bad[order], cols[0][order], cols[1][order], cols[2][order]], axis=1)
            new = np.r_[True, np.any(sk[1:] != sk[:-1], axis=1)]
            vstart = np.flatnonzero(new)
            vgroup, vvalid = sk[vstart, 0], ~sk[vstart, 1].astype(bool)
        m = len(vstart)
        cnt = np.diff(np.append(vstart, n))
        vid = np.repeat(np.arange(m), cnt)  # voxel of each sorted pixel
        keep = np.flatnonzero(vvalid)
        means = np.empty((len(keep), 3))
        for a in range(3):
            means[:, a] = (np.bincount(vid, weights=pts[a][order], minlength=m) / cnt)[keep]
        return order, vgroup[keep].astype(np.int64), means
