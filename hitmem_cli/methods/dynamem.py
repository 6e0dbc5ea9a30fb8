"""DynaMem as a baseline (hello-robot/stretch_ai, ``src/stretch/dynav``; REFERENCE.md section 4), on our perception.

Kept from the public code
-------------------------
* A sparse voxel semantic memory at 0.05 m (``VoxelizedPointcloud``): per voxel the mean position, the mean
  feature, the weight (points fused) and the tick of the latest frame that added to it (their ``obs_counts``);
  only points at camera depth 0.25-2.5 m are added.
* Removal on every frame, every phase (``VoxelizedPointcloud.clear_points``), before the frame's points are added:
  every stored voxel near the camera is projected into the new view with the frame's depth image and intrinsics;
  it is kept when it falls outside the image, behind the camera, farther than 2.5 m (REFERENCE.md; the version of
  ``clear_points`` we read uses 2.0 m), on a pixel without depth, or occluded (the depth image nearer than the voxel
  by more than 0.1 m); otherwise it should be visible, and it is deleted unless it is there (adaptation 1).
* Query: the cosine of each voxel's feature to the query's feature; the best voxel is the target if its similarity
  passes a threshold, else the memory has nothing. Their detector check in the voxel's latest image is the
  controller's verification (it goes, looks, reports).
* Lost-object search is not frontier based (``SparseVoxelMapNavigationSpace.sample_exploration``): an obstacle map
  at 0.1 m (``get_2d_map``: points in the height band 0.1-1.8 m are obstacles, any point below 1.8 m marks its cell
  explored, so does the robot's own footprint), navigable = explored and not obstacle, the reachable region = the
  navigable cells 8-connected to where the robot has been (``get_reachable_points``), candidate cells = the cells
  just outside it (``get_edges(reachable) & ~reachable``: obstacles and unknown cells on its border), history = the
  latest tick an obstacle-band point of the cell was seen, max-filtered over 7 x 7 cells, score =
  sigmoid(0.1 * ((t_now - t_last_seen) - 10)) (REFERENCE.md; the version of ``_time_heuristic`` we read has 24),
  never seen = 1, rounded up to 0.01; the best cell, nearest, is where to look next, after every failed look.

Adapted, and why
----------------
1. Features come per detection. Their voxels carry per-pixel CLIP features of the whole image and are re-added from
   every frame; ours carry the embeddings of the detections their points came from (perception hands out one
   feature per detection, DESIGN.md), so only detected things are in the memory and "is it there" is decided per
   detection: a voxel that should be visible is kept when, among the 4 nearest of this frame's detection point
   groups (points averaged per 0.05 m voxel and detection) within ``remove_radius_m`` = 0.1 m (two voxels; the
   points carry ~1-2.5 cm of depth noise at 1-2 m), one has a similar feature (cosine >= ``remove_feature_sim`` =
   0.7, the query floor). Their code deletes every visible point and re-adds what the frame shows; ours keeps a
   re-observed voxel, so its mean feature and weight survive. Their random 10% point subsample
   (``point_update_threshold`` 0.9) is not applied: our detection points are already voxel-downsampled at 2.5 cm.
2. Feature storage. A voxel's mean feature is kept as up to ``feature_slots`` = 4 (atom, weight) pairs over a table
   of atoms, the distinct detection embeddings (cosine >= ``atom_merge_sim`` = 0.99 share one: perturbed copies of
   a label's embedding are ~0.9996 apart, different labels at most 0.92), instead of a 384-d mean per voxel: the
   same mean up to < 1e-3 in cosine, and the per-frame update drops from ~40 ms to a few ms for ~20k voxels. A fifth
   atom in one voxel replaces its lightest (rare: a voxel where a mug meets a table holds two).
3. Query threshold. Their 0.21 is a CLIP image-text cosine. For MiniLM label embeddings: the same label ~1.0 (0.9998
   with perception's embedding noise), look-alikes 0.42-0.92, unrelated pairs median 0.41 and 99th percentile 0.63
   (measured for ``retrieval.RetrievalConfig.min_sim``). ``min_sim`` = 0.70 sits between unrelated and same-label,
   admits the look-alikes perception confuses (Cup/Mug 0.81) as CLIP's 0.21 admits near-synonyms, and is HitMem's
   floor, so the methods are compared at the same semantic gate. Furniture lookups (``kind="carrier"``) use
   ``carrier_min_sim`` = 0.93, HitMem's named-carrier floor, so "table" does not select a side table (0.84).
4. Instances. A candidate needs a box for the controller: the best voxel (ties: the lowest voxel key) is grown over
   26-connected voxels whose similarity to the query also passes the threshold; the cluster's box (plus half a
   voxel) and its weighted mean position make the candidate. After a failed look its box (plus a voxel) is
   excluded for the rest of the search (usually removal has deleted those voxels already).
5. Obstacle map. Built from the depth image on every frame, subsampled every ``depth_stride`` = 8th pixel in u and v
   (2500 rays at 400 x 400; at 2.5 m neighbouring rays are 10 cm apart, the cell size), kept as a 0.1 m sparse voxel
   grid of obstacle-band points (weight, last tick) so that it can be cleared like theirs: where a depth ray passes
   more than 0.1 m beyond a stored obstacle voxel (the subsampled band points are too sparse to re-add every voxel
   each frame the way their dense add does). Explored cells are sticky.
6. Reachable region seeds: every cell the camera has been in, with a 0.15 m disc (their ``local_radius``). Ties of
   the rounded score are broken by the distance to the ego's current position (their code measures to the map
   origin, which looks accidental; REFERENCE.md says "the best, nearest"), then by cell coordinates; t_now is the
   current tick (their code takes the newest history among the candidates).
7. The query loop, as stretch_ai's ``RobotAgent`` (``src/stretch/agent/robot_agent_dynamem.py``, read at commit
   8d52166b) runs it: ``navigate(text, max_step=10)`` calls ``execute_action`` at most 10 times, and each
   ``execute_action`` first does a ``look_around`` (four head pans at tilt -0.6, the map updated after each), then
   the query (``process_text``: the memory, else an exploration point), then moves. Here every ``next()`` is one
   such query: the search asks the shared body for a look-around first (``Search.look_around``: the ego turns in
   place through its four headings, every view perceived and handed to every method's memory as usual; 4 steps),
   and answers at most ``max_queries`` = 10 times per target (``look_around=false`` and a larger ``max_queries``
   give the loop of this file before the protocols issue). Besides, ours stops after ``max_explore`` = 20 places
   per search (kept, now looser than the 10 queries), and a place already tried excludes the candidate cells
   within ``explore_exclude_m`` = 0.5 m (cells that can never be seen, e.g. under furniture, would otherwise be
   chosen forever). The controller's step limit (500; a house's from benchmark version 4 on) applies as to every
   method.
8. Every query runs the same pipeline: the memory first (re-read on every ``next()``, so an object seen while
   exploring is taken at once), then exploration places (kind "place", stage "explore"; a box of +-0.25 m around
   (x, y, 0.5)). ``source`` and ``near`` are not used: DynaMem has no object relations.

Spatial hash: voxel keys are kept sorted with the 16 x 16-voxel xy chunk in the high bits, so the voxels near the
camera are a few contiguous key ranges (``_SparseVoxels.near``); per-frame work is vectorised numpy (measured on a
400 x 400 kitchen exploration stream on this 2-core CPU: ~7-12 ms per frame, HitMem's update ~17-23 ms). Imports:
numpy, scipy, ``hitmem_cli.memory`` (the box test, ``row_dots``), ``hitmem_cli.perception`` (types, label phrasing),
``hitmem_cli.methods``; never ``hitmem_cli.sim``.
"""

from __future__ import annotations

import math
import statistics
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from hitmem_cli.memory.fusion import in_box
from hitmem_cli.memory.graph import row_dots
from hitmem_cli.methods.base import MemoryMethod, Search, config_from_params
from hitmem_cli.methods.retrieval import Candidate
from hitmem_cli.perception.embeddings import label_text
from hitmem_cli.perception.types import Percept

STAGE_SEMANTIC = "semantic"
STAGE_EXPLORE = "explore"


# ---------------------------------------------------------------------------------------------- shared helpers


def _dot3(X: np.ndarray, m: np.ndarray) -> np.ndarray:
    """X @ m for (N, 3) rows and a 3-vector, as elementwise products and sums: the same bits on every CPU.
    BLAS's product is not (its kernels differ by CPU in their order and fused multiply-adds: with OpenBLAS's
    Sandybridge kernel forced, DynaMem's voxel map came out different from the one with the Haswell kernel it
    picks on an AMD EPYC, and both from the Intel Xeon's that made results/v1 before this change)."""
    return (X[:, 0] * m[0] + X[:, 1] * m[1]) + X[:, 2] * m[2]


def _times3(X: np.ndarray, M: np.ndarray) -> np.ndarray:
    """X @ M for (N, 3) rows and a 3 x 3 matrix, column by column with ``_dot3``."""
    return np.stack([_dot3(X, M[:, j]) for j in range(3)], axis=1)


def project_to_image(points: np.ndarray, percept: Percept) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """World points (N, 3) -> (u, v, z-depth, in_image) for the percept's camera and depth image.

    Camera frame: x right, y up, looking along -z; pixel (u, v) is the one whose centre back-projects near the
    point (``u = floor(fx x / d + cx)``, ``v = floor(cy - fy y / d)``). ``in_image``: in front (d > 0.01 m) and
    inside the image; u and v are clipped to the image so they can index it either way."""
    P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    R = np.asarray(percept.cam_rot, dtype=np.float64).reshape(3, 3)
    q = _times3(P - np.asarray(percept.cam_pos, dtype=np.float64).reshape(1, 3), R)  # rows: R^T (p - c)
    d = -q[:, 2]
    K = np.asarray(percept.intrinsics, dtype=np.float64)
    h, w = percept.depth.shape
    front = d > 0.01
    with np.errstate(divide="ignore", invalid="ignore"):
        uf = np.where(front, K[0, 0] * q[:, 0] / np.where(front, d, 1.0) + K[0, 2], -1.0)
        vf = np.where(front, K[1, 2] - K[1, 1] * q[:, 1] / np.where(front, d, 1.0), -1.0)
    inside = front & (uf >= 0) & (uf < w) & (vf >= 0) & (vf < h)
    u = np.clip(np.floor(uf), 0, w - 1).astype(np.int64)
    v = np.clip(np.floor(vf), 0, h - 1).astype(np.int64)
    return u, v, d, inside


def camera_depth(points: np.ndarray, percept: Percept) -> np.ndarray:
    """z-depth (m, along the optical axis) of world points (N, 3) in the percept's camera."""
    R = np.asarray(percept.cam_rot, dtype=np.float64).reshape(3, 3)
    c = np.asarray(percept.cam_pos, dtype=np.float64).reshape(1, 3)
    return -_dot3(np.asarray(points, dtype=np.float64).reshape(-1, 3) - c, R[:, 2])


def _sigmoid(x):
    with np.errstate(over="ignore"):
        return 1.0 / (1.0 + np.exp(-np.asarray(x, dtype=np.float64)))


# ---------------------------------------------------------------------------------------------- the voxel grid

_OFF = 1 << 15  # voxel index offset: indices in [-32768, 32767] (1.6 km at 0.05 m)
_MAXI = (1 << 16) - 1
_CI, _CJ, _IL, _JL = 36, 24, 20, 16  # bit positions: chunk i, chunk j, i within chunk, j within chunk; k in 0-15
_NEIGHBOURS = np.array([(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)
                        if (a, b, c) != (0, 0, 0)], dtype=np.int64)


def _encode(ijk: np.ndarray) -> np.ndarray:
    """Voxel indices (N, 3) -> int64 keys, chunk-major: (i >> 4, j >> 4) in the high bits (the spatial hash)."""
    i = np.clip(ijk[:, 0] + _OFF, 0, _MAXI)
    j = np.clip(ijk[:, 1] + _OFF, 0, _MAXI)
    k = np.clip(ijk[:, 2] + _OFF, 0, _MAXI)
    return ((i >> 4) << _CI) | ((j >> 4) << _CJ) | ((i & 15) << _IL) | ((j & 15) << _JL) | k


def _group(points: np.ndarray, voxel_m: float, tag: np.ndarray | None = None, n_tags: int = 1):
    """Points (N, 3) grouped by (voxel, tag): (keys, ijk, position sums, counts, tags), one row per group."""
    ijk = np.floor(points / voxel_m).astype(np.int64)
    key = _encode(ijk)
    code = key if tag is None else key * n_tags + tag
    _, first, inv, cnt = np.unique(code, return_index=True, return_inverse=True, return_counts=True)
    inv = inv.ravel()
    psum = np.stack([np.bincount(inv, weights=points[:, d], minlength=len(cnt)) for d in range(3)], axis=1)
    return key[first], ijk[first], psum, cnt, (None if tag is None else tag[first])


class _SparseVoxels:
    """A sparse voxel grid: per voxel mean position (3,), weight (points fused), latest tick, indices (3,) and
    optionally ``slots`` feature slots (atom id, weight): the voxel's mean feature is sum_k w_k A[atom_k] / sum_k w_k
    over the method's atom table A. Keys are kept sorted (``keys``, with ``slot`` the row of each key in the
    per-voxel arrays, which never move: deleting frees rows, adding reuses them)."""

    def __init__(self, voxel_m: float, slots: int = 0, capacity: int = 1024):
        self.voxel_m = float(voxel_m)
        self.n_slots = int(slots)
        self.keys = np.empty(0, np.int64)
        self.slot = np.empty(0, np.int64)
        self.pos = np.zeros((capacity, 3))
        self.weight = np.zeros(capacity)
        self.last = np.zeros(capacity, np.int64)
        self.ijk = np.zeros((capacity, 3), np.int64)
        self.atom = np.full((capacity, self.n_slots), -1, np.int64)
        self.aw = np.zeros((capacity, self.n_slots))
        self._top = 0  # rows [0, _top) have been used
        self._free = np.empty(0, np.int64)
        self.removed = 0  # voxels deleted so far

    def __len__(self) -> int:
        return len(self.keys)

    def _alloc(self, n: int) -> np.ndarray:
        take = self._free[:n]
        self._free = self._free[n:]
        m = n - len(take)
        if self._top + m > len(self.weight):
            cap = max(2 * len(self.weight), self._top + m)
            for name in ("pos", "weight", "last", "ijk", "atom", "aw"):
                old = getattr(self, name)
                new = np.full((cap,) + old.shape[1:], -1 if name == "atom" else 0, old.dtype)
                new[: self._top] = old[: self._top]
                setattr(self, name, new)
        rows = np.concatenate([take, np.arange(self._top, self._top + m, dtype=np.int64)])
        self._top += m
        self.atom[rows] = -1
        self.aw[rows] = 0.0
        return rows

    def lookup(self, keys: np.ndarray) -> np.ndarray:
        """Rows of the given keys (-1 where absent)."""
        if len(self.keys) == 0:
            return np.full(len(keys), -1, np.int64)
        i = np.minimum(np.searchsorted(self.keys, keys), len(self.keys) - 1)
        return np.where(self.keys[i] == keys, self.slot[i], -1)

    def add_groups(self, keys: np.ndarray, ijk: np.ndarray, psum: np.ndarray, cnt: np.ndarray, tick: int,
                   atoms: np.ndarray | None = None) -> None:
        """Fuse grouped points (``_group`` rows; a voxel may appear once per atom): mean position weighted by point
        counts, weight += count, last = tick; with atoms, each group's count goes to its atom's slot (a new atom
        takes a free slot, or replaces the lightest one when all are taken)."""
        if len(keys) == 0:
            return
        uk, first, inv = np.unique(keys, return_index=True, return_inverse=True)
        inv = inv.ravel()
        vsum = np.stack([np.bincount(inv, weights=psum[:, d], minlength=len(uk)) for d in range(3)], axis=1)
        vcnt = np.bincount(inv, weights=cnt, minlength=len(uk))
        rows = self.lookup(uk)
        old = rows >= 0
        if old.any():
            r = rows[old]
            w = self.weight[r]
            self.pos[r] = (w[:, None] * self.pos[r] + vsum[old]) / (w + vcnt[old])[:, None]
            self.weight[r] = w + vcnt[old]
            self.last[r] = tick
        new = ~old
        if new.any():
            nk = uk[new]
            r = self._alloc(len(nk))
            rows[new] = r
            self.pos[r] = vsum[new] / vcnt[new, None]
            self.weight[r] = vcnt[new]
            self.last[r] = tick
            self.ijk[r] = ijk[first[new]]
            at = np.searchsorted(self.keys, nk)
            self.keys = np.insert(self.keys, at, nk)
            self.slot = np.insert(self.slot, at, r)
        if self.n_slots and atoms is not None:
            self._add_to_slots(rows[inv], np.asarray(atoms, np.int64), np.asarray(cnt, np.float64))

    def _add_to_slots(self, rows: np.ndarray, atoms: np.ndarray, cnt: np.ndarray) -> None:
        order = np.lexsort((atoms, rows))
        rows, atoms, cnt = rows[order], atoms[order], cnt[order]
        start = np.r_[0, np.flatnonzero(np.diff(rows)) + 1]
        rank = np.arange(len(rows)) - np.repeat(start, np.diff(np.r_[start, len(rows)]))
        for k in range(int(rank.max()) + 1):  # one pass per group of a voxel: no row twice in a pass
            sel = rank == k
            r, a, n = rows[sel], atoms[sel], cnt[sel]
            match = self.atom[r] == a[:, None]
            has = match.any(axis=1)
            col = np.where(has, np.argmax(match, axis=1), 0)
            empty = self.atom[r] < 0
            col = np.where(has, col, np.where(empty.any(axis=1), np.argmax(empty, axis=1),
                                              np.argmin(self.aw[r], axis=1)))
            self.aw[r, col] = np.where(has, self.aw[r, col] + n, n)
            self.atom[r, col] = a

    def remove_at(self, idx: np.ndarray) -> None:
        """Delete the voxels at sorted positions ``idx``."""
        if len(idx) == 0:
            return
        keep = np.ones(len(self.keys), bool)
        keep[idx] = False
        rows = self.slot[~keep]
        self.weight[rows] = 0.0
        self._free = np.concatenate([self._free, rows])
        self.keys, self.slot = self.keys[keep], self.slot[keep]
        self.removed += int(len(rows))

    def near(self, center: np.ndarray, radius_m: float) -> np.ndarray:
        """Sorted positions of the voxels whose xy chunk meets the square of half-size radius around center."""
        if len(self.keys) == 0:
            return np.empty(0, np.int64)
        lo = np.floor((np.asarray(center[:2], float) - radius_m) / self.voxel_m).astype(np.int64) + _OFF
        hi = np.floor((np.asarray(center[:2], float) + radius_m) / self.voxel_m).astype(np.int64) + _OFF
        (ci0, cj0), (ci1, cj1) = np.clip(lo, 0, _MAXI) >> 4, np.clip(hi, 0, _MAXI) >> 4
        ci = np.arange(ci0, ci1 + 1, dtype=np.int64)
        a = np.searchsorted(self.keys, (ci << _CI) | (cj0 << _CJ))
        b = np.searchsorted(self.keys, (ci << _CI) | ((cj1 + 1) << _CJ))
        return np.concatenate([np.arange(x, y) for x, y in zip(a, b, strict=True)])

    def neighbours(self, rows: np.ndarray) -> np.ndarray:
        """Rows of the stored 26-neighbours of the given rows (unique, sorted)."""
        nb = (self.ijk[rows][:, None, :] + _NEIGHBOURS[None]).reshape(-1, 3)
        out = self.lookup(_encode(nb))
        return np.unique(out[out >= 0])


class _Atoms:
    """The feature table: detection embeddings whose cosine to an atom is >= ``merge_sim`` share it (the first
    embedding seen), so a voxel's mean feature is a weighted sum of a few atoms. Perturbed copies of one label's
    embedding have cosine ~0.9996, different labels of the vocabulary at most 0.92 (Towel/HandTowel): at 0.99 the
    atoms are the perceived labels, and a voxel's cosines move by < 1e-3 against averaging the raw embeddings."""

    def __init__(self, merge_sim: float):
        self.merge_sim = float(merge_sim)
        self.A = np.zeros((0, 0))
        self.G = np.zeros((0, 0))  # Gram matrix A A^T

    def __len__(self) -> int:
        return len(self.A)

    def assign(self, emb: np.ndarray) -> np.ndarray:
        ids = np.empty(len(emb), np.int64)
        for n, e in enumerate(np.asarray(emb, np.float64)):
            e = e / max(math.sqrt(float(np.einsum("i,i->", e, e))), 1e-12)
            if len(self.A):
                s = row_dots(self.A, e)
                k = int(np.argmax(s))
                if s[k] >= self.merge_sim:
                    ids[n] = k
                    continue
                g = np.r_[s, 1.0]
                self.A = np.vstack([self.A, e])
                self.G = np.block([[self.G, s[:, None]], [g[None, :]]])
            else:
                self.A, self.G = e[None, :].copy(), np.ones((1, 1))
            ids[n] = len(self.A) - 1
        return ids

    def voxel_norms(self, atom: np.ndarray, aw: np.ndarray) -> np.ndarray:
        """|sum_k w_k A[atom_k]| for slot arrays (M, K)."""
        a = np.maximum(atom, 0)
        w = np.where(atom >= 0, aw, 0.0)
        sq = np.einsum("mk,mkl,ml->m", w, self.G[a[:, :, None], a[:, None, :]], w)
        return np.sqrt(np.maximum(sq, 1e-24))

    def cosines_to_atoms(self, atom: np.ndarray, aw: np.ndarray, targets: np.ndarray) -> np.ndarray:
        """Cosine of each voxel's mean feature (slots (M, K)) to atoms ``targets`` (M, J) -> (M, J)."""
        a = np.maximum(atom, 0)
        w = np.where(atom >= 0, aw, 0.0)
        num = np.einsum("mk,mkj->mj", w, self.G[a[:, :, None], targets[:, None, :]])
        return num / self.voxel_norms(atom, aw)[:, None]

    def cosines_to(self, atom: np.ndarray, aw: np.ndarray, query: np.ndarray) -> np.ndarray:
        """Cosine of each voxel's mean feature to a unit query vector (D,) -> (M,)."""
        if len(self.A) == 0:
            return np.zeros(len(atom))
        aq = row_dots(self.A, np.asarray(query, np.float64))
        w = np.where(atom >= 0, aw, 0.0)
        return (w * aq[np.maximum(atom, 0)]).sum(axis=1) / self.voxel_norms(atom, aw)


class _Grid2D:
    """Dense, growing 2-D boolean layers over cells of ``cell_m`` (explored, visited)."""

    def __init__(self, cell_m: float, pad: int = 16):
        self.cell_m, self.pad = float(cell_m), int(pad)
        self.origin = np.zeros(2, np.int64)  # cell index of [0, 0]
        self.explored = np.zeros((0, 0), bool)
        self.visited = np.zeros((0, 0), bool)

    def cells(self, xy: np.ndarray) -> np.ndarray:
        return np.floor(np.asarray(xy, float).reshape(-1, 2) / self.cell_m).astype(np.int64)

    def _ensure(self, cells: np.ndarray) -> None:
        lo, hi = cells.min(axis=0), cells.max(axis=0)
        shape = np.array(self.explored.shape, np.int64)
        if self.explored.size and np.all(lo >= self.origin) and np.all(hi < self.origin + shape):
            return
        new_lo = np.minimum(lo - self.pad, self.origin) if self.explored.size else lo - self.pad
        new_hi = np.maximum(hi + self.pad + 1, self.origin + shape) if self.explored.size else hi + self.pad + 1
        size = tuple(int(s) for s in new_hi - new_lo)
        off = self.origin - new_lo
        for name in ("explored", "visited"):
            old = getattr(self, name)
            new = np.zeros(size, bool)
            if old.size:
                new[off[0]: off[0] + old.shape[0], off[1]: off[1] + old.shape[1]] = old
            setattr(self, name, new)
        self.origin = new_lo

    def mark(self, layer: str, cells: np.ndarray) -> None:
        if len(cells) == 0:
            return
        self._ensure(cells)
        getattr(self, layer)[cells[:, 0] - self.origin[0], cells[:, 1] - self.origin[1]] = True


# ---------------------------------------------------------------------------------------------- the method


@dataclass(frozen=True)
class DynaMemConfig:
    """DynaMem's knobs (``--set name=value``); the module docstring gives the reasons."""

    voxel_m: float = 0.05  # semantic voxel size (public code: 0.05)
    min_depth_m: float = 0.25  # only points at camera depth in [min, max] are added (public code: 0.25-2.5)
    max_depth_m: float = 2.5
    remove_max_depth_m: float = 2.5  # removal: voxels farther than this from the camera are kept
    occlusion_tol_m: float = 0.1  # removal: occluded when the depth image is nearer than the voxel by more
    remove_radius_m: float = 0.1  # removal: "there" = a detection point of a similar feature this close
    remove_feature_sim: float = 0.7  # removal: cosine for "a similar feature"
    min_sim: float = 0.7  # query: accept the best voxel if its cosine to the query is above this (CLIP's 0.21)
    carrier_min_sim: float = 0.93  # furniture lookups: HitMem's named-carrier floor
    atom_merge_sim: float = 0.99  # embeddings this close share a feature atom
    feature_slots: int = 4  # feature atoms kept per voxel
    cluster_max_voxels: int = 20000  # region growing of a candidate stops here
    cell_m: float = 0.1  # obstacle map cell (public code: 0.1)
    obs_min_height_m: float = 0.1  # obstacle band (public code: 0.1-1.8 m)
    obs_max_height_m: float = 1.8
    obs_min_points: int = 1  # a column with at least this weight of band points is an obstacle
    depth_stride: int = 8  # obstacle map: every n-th depth pixel in u and v
    history_filter: int = 7  # max filter over the last-seen map (public code: 7 cells)
    time_smooth: float = 0.1  # score = sigmoid(time_smooth * ((t_now - t_last) - time_threshold))
    time_threshold: float = 10.0
    visited_radius_m: float = 0.15  # the robot's own footprint marks explored, reachable-seed cells
    place_z_m: float = 0.5  # an exploration place is a box of +-place_half_m around (x, y, place_z_m)
    place_half_m: float = 0.25
    explore_exclude_m: float = 0.5  # candidate cells this close to a place already tried are skipped
    max_explore: int = 20  # exploration places per search
    max_queries: int = 10  # answers per search: navigate(max_step=10) (docstring, 7)
    look_around: bool = True  # a turn in place before each query: execute_action's look_around (docstring, 7)

    def __post_init__(self):
        for name in ("voxel_m", "cell_m", "max_depth_m", "remove_max_depth_m", "remove_radius_m", "place_half_m"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        if not 0 <= self.min_depth_m < self.max_depth_m:
            raise ValueError("min_depth_m must be in [0, max_depth_m)")
        if min(self.depth_stride, self.history_filter, self.cluster_max_voxels, self.feature_slots) < 1:
            raise ValueError("depth_stride, history_filter, cluster_max_voxels and feature_slots must be >= 1")
        if self.max_explore < 0 or self.max_queries < 0:
            raise ValueError("max_explore and max_queries must be >= 0")


class DynaMem(MemoryMethod):
    """DynaMem: a voxel semantic memory cleared by every new view, with time-based lost-object exploration."""

    name = "dynamem"

    def __init__(self, encoder, params: dict[str, Any] | None = None):
        self.encoder = encoder
        self.config = cfg = config_from_params(DynaMemConfig, params, self.name)
        self.semantic = _SparseVoxels(cfg.voxel_m, slots=cfg.feature_slots)
        self.atoms = _Atoms(cfg.atom_merge_sim)
        self.obstacles = _SparseVoxels(cfg.cell_m)
        self.grid = _Grid2D(cfg.cell_m)
        self.now = 0
        self.cam_xy = np.zeros(2)
        self.frames = 0
        self._ms: list[float] = []

    # ---- per frame -------------------------------------------------------------------------------------------

    def observe(self, percept: Percept, phase: str) -> None:
        """Every frame of every phase: remove what this view should see but does not, add its detection points,
        update the obstacle map."""
        t0 = time.perf_counter()
        cfg = self.config
        self.frames += 1
        self.now = max(self.now, int(percept.tick))
        cam = np.asarray(percept.cam_pos, dtype=np.float64)
        self.cam_xy = cam[:2].copy()
        r = cfg.visited_radius_m
        disc = np.array([(dx, dy) for dx in (-r, 0.0, r) for dy in (-r, 0.0, r) if math.hypot(dx, dy) <= r + 1e-9])
        cells = self.grid.cells(cam[:2] + disc)  # mark sets cells True: repeats need no np.unique
        self.grid.mark("visited", cells)
        self.grid.mark("explored", cells)
        has_depth = percept.depth is not None and percept.intrinsics is not None
        groups = self._detection_groups(percept)
        if has_depth and len(self.semantic):
            self._remove_unseen(percept, groups)
        if groups is not None:
            keys, ijk, psum, cnt, atom, add = groups
            self.semantic.add_groups(keys[add], ijk[add], psum[add], cnt[add], self.now, atom[add])
        if has_depth:
            self._update_obstacles(percept)
        self._ms.append((time.perf_counter() - t0) * 1000.0)

    def _detection_groups(self, percept: Percept):
        """This frame's detection points within removal range, grouped by (voxel, detection, addable): keys, ijk,
        position sums, counts, atom, addable (camera depth in [min_depth_m, max_depth_m]); None without points."""
        cfg = self.config
        dets = [d for d in percept.detections if len(d.points)]
        if not dets:
            return None
        pts = np.concatenate([np.asarray(d.points, dtype=np.float64).reshape(-1, 3) for d in dets])
        det = np.repeat(np.arange(len(dets)), [len(d.points) for d in dets])
        depth = camera_depth(pts, percept)
        near = depth <= max(cfg.max_depth_m, cfg.remove_max_depth_m + cfg.remove_radius_m)
        if not near.any():
            return None
        pts, det, depth = pts[near], det[near], depth[near]
        addable = (depth >= cfg.min_depth_m) & (depth <= cfg.max_depth_m)
        atoms = self.atoms.assign(np.stack([d.embedding for d in dets]))
        keys, ijk, psum, cnt, tag = _group(pts, cfg.voxel_m, det * 2 + addable, 2 * len(dets))
        return keys, ijk, psum, cnt, atoms[tag // 2], (tag % 2).astype(bool)

    def _remove_unseen(self, percept: Percept, groups) -> None:
        """clear_points: delete the voxels this view should see but does not (adaptation 1)."""
        cfg, sem = self.config, self.semantic
        idx = sem.near(percept.cam_pos, cfg.remove_max_depth_m + cfg.voxel_m)
        if len(idx) == 0:
            return
        rows = sem.slot[idx]
        u, v, d, ok = project_to_image(sem.pos[rows], percept)
        ok &= d <= cfg.remove_max_depth_m
        D = np.asarray(percept.depth)[v, u].astype(np.float64)  # gather, then widen (exact): not the whole image
        ok &= (D >= 0.01) & (D >= d - cfg.occlusion_tol_m)
        cand = np.flatnonzero(ok)
        if len(cand) == 0:
            return
        present = np.zeros(len(cand), bool)
        if groups is not None:
            keys, _, psum, cnt, atom, _ = groups
            k = min(4, len(keys))
            tree = cKDTree(psum / cnt[:, None], balanced_tree=False, compact_nodes=False)
            dist, nn = tree.query(sem.pos[rows[cand]], k=k, distance_upper_bound=cfg.remove_radius_m)
            dist, nn = dist.reshape(len(cand), k), nn.reshape(len(cand), k)
            found = np.isfinite(dist)
            hit = found.any(axis=1)
            if hit.any():
                r = rows[cand[hit]]
                targets = atom[np.where(found[hit], nn[hit], 0)]
                sim = self.atoms.cosines_to_atoms(sem.atom[r], sem.aw[r], targets)
                present[hit] = (found[hit] & (sim >= cfg.remove_feature_sim)).any(axis=1)
        sem.remove_at(idx[cand[~present]])

    def _update_obstacles(self, percept: Percept) -> None:
        """The 0.1 m obstacle map from a depth subsample: clear what rays pass through, add band points."""
        cfg, obs = self.config, self.obstacles
        depth = np.asarray(percept.depth)  # pixels are gathered, then widened to float64 (exact)
        if len(obs):
            idx = obs.near(percept.cam_pos, cfg.max_depth_m + cfg.cell_m)
            if len(idx):
                u, v, d, ok = project_to_image(obs.pos[obs.slot[idx]], percept)
                D = depth[v, u].astype(np.float64)
                through = ok & (d <= cfg.max_depth_m) & (D >= 0.01) & (D > d + cfg.occlusion_tol_m)
                obs.remove_at(idx[through])
        s = cfg.depth_stride
        h, w = depth.shape
        vv, uu = np.mgrid[s // 2: h: s, s // 2: w: s]
        d = depth[vv, uu].ravel().astype(np.float64)
        ok = (d >= cfg.min_depth_m) & (d <= cfg.max_depth_m)
        if not ok.any():
            return
        K = np.asarray(percept.intrinsics, dtype=np.float64)
        d, uu, vv = d[ok], uu.ravel()[ok], vv.ravel()[ok]
        cam = np.stack([(uu + 0.5 - K[0, 2]) * d / K[0, 0], -(vv + 0.5 - K[1, 2]) * d / K[1, 1], -d], axis=1)
        world = _times3(cam, np.asarray(percept.cam_rot, dtype=np.float64).T) + np.asarray(percept.cam_pos, float)
        z = world[:, 2]
        low = z < cfg.obs_max_height_m
        self.grid.mark("explored", self.grid.cells(world[low, :2]))  # repeated cells are marked once anyway
        band = (z >= cfg.obs_min_height_m) & low
        if band.any():
            keys, ijk, psum, cnt, _ = _group(world[band], cfg.cell_m)
            obs.add_groups(keys, ijk, psum, cnt, self.now)

    # ---- the 2-D map and the exploration places ----------------------------------------------------------------

    def exploration_map(self) -> dict[str, Any]:
        """The lost-object search's view of the map: arrays over one window of cells (index [i, j] is cell
        origin + (i, j)): obstacle, explored, reachable, edge (candidate cells), history (-1: never seen, after the
        max filter), score (rounded up to 0.01; NaN off the edge)."""
        cfg, grid, obs = self.config, self.grid, self.obstacles
        rows = obs.slot
        ij = obs.ijk[rows][:, :2]
        lo = grid.origin.copy()
        hi = grid.origin + np.array(grid.explored.shape)
        if len(ij):
            lo, hi = np.minimum(lo, ij.min(axis=0) - 2), np.maximum(hi, ij.max(axis=0) + 3)
        shape = tuple(int(x) for x in hi - lo)
        explored = np.zeros(shape, bool)
        visited = np.zeros(shape, bool)
        o = grid.origin - lo
        gs = grid.explored.shape
        explored[o[0]: o[0] + gs[0], o[1]: o[1] + gs[1]] = grid.explored
        visited[o[0]: o[0] + gs[0], o[1]: o[1] + gs[1]] = grid.visited
        weight = np.zeros(shape)
        history = np.full(shape, -1, np.int64)
        if len(ij):
            ii, jj = ij[:, 0] - lo[0], ij[:, 1] - lo[1]
            np.add.at(weight, (ii, jj), obs.weight[rows])
            np.maximum.at(history, (ii, jj), obs.last[rows])
        obstacle = weight >= max(cfg.obs_min_points, 1e-9)
        explored |= obstacle
        navigable = explored & ~obstacle
        eight = np.ones((3, 3), bool)
        labels, _ = ndimage.label(navigable, structure=eight)
        seeds = np.unique(labels[visited & navigable])
        seeds = seeds[seeds > 0]
        if len(seeds) == 0 and navigable.any():  # the camera never stood on a free cell: the nearest free one
            free = np.argwhere(navigable)
            here = np.floor(self.cam_xy / cfg.cell_m).astype(np.int64) - lo
            near = free[np.lexsort((free[:, 1], free[:, 0], np.hypot(*(free - here).T)))[0]]
            seeds = np.array([labels[near[0], near[1]]])
        reachable = np.isin(labels, seeds) & (labels > 0)
        edge = ndimage.binary_dilation(reachable, structure=eight) & ~reachable
        soft = ndimage.maximum_filter(history, size=cfg.history_filter, mode="constant", cval=-1)
        age = (self.now - soft).astype(np.float64)
        score = np.where(soft < 0, 1.0, _sigmoid(cfg.time_smooth * (age - cfg.time_threshold)))
        score = np.ceil(np.round(score * 100.0, 9)) / 100.0
        return {"origin": lo, "cell_m": cfg.cell_m, "obstacle": obstacle, "explored": explored,
                "reachable": reachable, "edge": edge, "history": soft, "score": np.where(edge, score, np.nan)}

    def exploration_places(self, exclude_xy: list[np.ndarray] | None = None, limit: int | None = None) -> list[dict]:
        """Candidate cells best first: rounded score descending, then distance to the ego, then x, then y. Each:
        {"xy": (2,), "score", "history" (-1 never seen), "distance_m"}. Cells within explore_exclude_m of an
        ``exclude_xy`` point are left out."""
        cfg = self.config
        m = self.exploration_map()
        cells = np.argwhere(m["edge"])
        if len(cells) == 0:
            return []
        xy = (cells + m["origin"] + 0.5) * cfg.cell_m
        if exclude_xy:
            ex = np.asarray(exclude_xy, float).reshape(-1, 2)
            far = np.min(np.linalg.norm(xy[:, None, :] - ex[None], axis=2), axis=1) > cfg.explore_exclude_m
            cells, xy = cells[far], xy[far]
        if len(cells) == 0:
            return []
        score = m["score"][cells[:, 0], cells[:, 1]]
        dist = np.round(np.linalg.norm(xy - self.cam_xy, axis=1), 9)
        order = np.lexsort((cells[:, 1], cells[:, 0], dist, -score))
        if limit is not None:
            order = order[:limit]
        return [{"xy": xy[k], "score": float(score[k]), "history": int(m["history"][cells[k, 0], cells[k, 1]]),
                 "distance_m": float(dist[k]), "cell": (int(cells[k, 0] + m["origin"][0]),
                                                        int(cells[k, 1] + m["origin"][1]))} for k in order]

    def place_candidate(self, place: dict, label: str) -> Candidate:
        cfg = self.config
        x, y = (float(c) for c in place["xy"])
        c = np.array([x, y, cfg.place_z_m])
        h = cfg.place_half_m
        ci, cj = place["cell"]
        node_id = (ci + _OFF) * (1 << 16) + (cj + _OFF)
        return Candidate(kind="place", node_id=int(node_id), label=label, position=c, bbox_min=c - h, bbox_max=c + h,
                         score=place["score"], stage=STAGE_EXPLORE)

    # ---- the memory query ----------------------------------------------------------------------------------------

    def query(self, query: np.ndarray, min_sim: float, exclude: list[tuple[np.ndarray, np.ndarray]] = ()):
        """The best voxel above ``min_sim`` (outside the ``exclude`` boxes) grown into its cluster:
        (seed key, similarity, rows of the cluster) or None."""
        sem = self.semantic
        if len(sem) == 0:
            return None
        rows = sem.slot
        sims = self.atoms.cosines_to(sem.atom[rows], sem.aw[rows], query)
        P = sem.pos[rows]
        allowed = np.ones(len(rows), bool)
        for lo, hi in exclude:
            allowed &= ~in_box(P, lo, hi)
        ok = allowed & (sims > min_sim)
        if not ok.any():
            return None
        best = int(np.flatnonzero(ok)[np.argmax(sims[ok])])  # first max: the lowest key among ties
        good = np.zeros(sem._top, bool)
        good[rows[ok]] = True
        cluster = np.array([rows[best]])
        seen = np.zeros(sem._top, bool)
        seen[cluster] = True
        frontier = cluster
        while len(frontier) and len(cluster) < self.config.cluster_max_voxels:
            nb = sem.neighbours(frontier)
            nb = nb[good[nb] & ~seen[nb]]
            seen[nb] = True
            cluster = np.concatenate([cluster, nb])
            frontier = nb
        return int(sem.keys[best]), float(sims[best]), cluster[: self.config.cluster_max_voxels]

    def object_candidate(self, query: np.ndarray, category: str, kind: str, min_sim: float,
                         exclude: list[tuple[np.ndarray, np.ndarray]] = ()) -> Candidate | None:
        hit = self.query(query, min_sim, exclude)
        if hit is None:
            return None
        key, sim, rows = hit
        sem = self.semantic
        P, w = sem.pos[rows], sem.weight[rows]
        half = sem.voxel_m / 2
        return Candidate(kind=kind, node_id=key, label=category, position=(P * w[:, None]).sum(0) / w.sum(),
                         bbox_min=P.min(axis=0) - half, bbox_max=P.max(axis=0) + half, score=sim, stage=STAGE_SEMANTIC,
                         sim=sim)

    def search(self, category: str, *, kind: str = "object", source: str | None = None,
               near: str | None = None) -> Search:
        return DynaMemSearch(self, category, kind=kind)

    def stats(self) -> dict[str, Any]:
        """Memory size: memory_nodes = semantic voxels (DynaMem's memory unit), voxels removed so far, feature atoms,
        obstacle voxels, explored 2-D cells."""
        sem = self.semantic
        return {"memory_nodes": len(sem), "memory_voxels": len(sem), "removed_voxels": sem.removed,
                "feature_atoms": len(self.atoms), "obstacle_voxels": len(self.obstacles),
                "explored_cells": int(self.grid.explored.sum())}

    def timing(self) -> dict[str, float]:
        ms = self._ms
        return {"memory_update_ms_median": round(statistics.median(ms), 2) if ms else 0.0}


class DynaMemSearch(Search):
    """One target: the memory's best cluster while there is one (re-read on every call), else the next
    exploration place; a failed look excludes that cluster's box or that place's surroundings."""

    def __init__(self, method: DynaMem, category: str, *, kind: str = "object"):
        self.method, self.category = method, category
        self.kind = "carrier" if kind == "carrier" else "object"
        cfg = method.config
        self.min_sim = cfg.carrier_min_sim if self.kind == "carrier" else cfg.min_sim
        self.query = np.asarray(method.encoder.encode([label_text(category)])[0], dtype=np.float64)
        self.attempts: list[dict[str, Any]] = []
        self.tried_boxes: list[tuple[np.ndarray, np.ndarray]] = []
        self.tried_places: list[np.ndarray] = []
        self.relocation_started = False
        self.relocation_trigger: str | None = None
        self.relocation_found = False
        self.done = False
        self.look_around = cfg.look_around  # the body turns in place before each next() (docstring, 7)

    def next(self) -> Candidate | None:
        if self.done or len(self.attempts) >= self.method.config.max_queries:
            return None
        m = self.method
        c = m.object_candidate(self.query, self.category, self.kind, self.min_sim, self.tried_boxes)
        if c is not None:
            return c
        if len(self.tried_places) >= m.config.max_explore:
            return None
        places = m.exploration_places(self.tried_places, limit=1)
        if not places:
            return None
        if not self.relocation_started:
            self.relocation_started = True
            self.relocation_trigger = "conflict" if self.tried_boxes else "no_candidate"
        return m.place_candidate(places[0], self.category)

    def report(self, candidate: Candidate, found: bool) -> None:
        if self.done:
            raise RuntimeError("the search is over (the target was found)")
        self.attempts.append(candidate.attempt(found))
        if found:
            self.done = True
            self.relocation_found = self.relocation_started
            return
        if candidate.kind == "place":
            self.tried_places.append(np.asarray(candidate.position[:2], dtype=np.float64))
        else:
            pad = self.method.config.voxel_m
            self.tried_boxes.append((np.asarray(candidate.bbox_min) - pad, np.asarray(candidate.bbox_max) + pad))

    def record(self) -> dict[str, Any]:
        return {"target": self.category, "kind": self.kind, "attempts": [dict(a) for a in self.attempts],
                "found": self.done, "relocation_started": self.relocation_started,
                "relocation_trigger": self.relocation_trigger, "relocation_found": self.relocation_found,
                "explore_places": len(self.tried_places)}
