"""DBSCAN with open3d's labels (``PointCloud.cluster_dbscan``), without listing every neighbour pair.

open3d's algorithm (``cpp/open3d/geometry/PointCloudCluster.cpp``): a point's neighbours are the points whose
squared distance ``(dx*dx + dy*dy) + dz*dz`` is strictly below ``eps*eps`` (nanoflann's radius search), itself
included; a point with >= ``min_points`` neighbours is a core point; clusters are the connected components of core
points under that relation, numbered in the order open3d meets their first core point (ascending index); a
non-core point within reach of a core point takes the lowest-numbered such cluster (the first one to expand over
it); every other point is noise (-1).

open3d lists all neighbours of every point (about 120 per point for ConceptGraphs' 2.5 cm clouds and 0.1 m eps),
and that is most of its time. Here, for the same labels:

* core points: a point is core iff its ``min_points``-th nearest neighbour is within eps (a k-nearest query);
* components: the core points joined to the core points among those k nearest, then components merged while any
  core point of one lies within eps of a core point of another (one nearest query per component);
* border points: a nearest query against each cluster's core points, in cluster order.

When the k-nearest graph leaves many components (a small ``min_points``, a scattered cloud), the component and
border steps fall back to the full neighbour pairs. Distances from the trees are only used to find candidates;
every kept neighbour is re-tested with open3d's expression. Measured on 317 ConceptGraphs clouds of an episode
(median 1.1k, up to 42k points) with one thread: 1.8 s against open3d's 4.1 s, equal labels
(``tests/test_dbscan.py`` compares with open3d on random, grid and duplicated clouds).
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from hitmem_cli.memory.fusion import NearTree

MAX_MERGE_COMPONENTS = 8  # more components of the k-nearest graph than this: use the full neighbour pairs


def _sq_dist(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """open3d's (nanoflann's) squared distance, summed in its order."""
    d = a - b
    return (d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1]) + d[..., 2] * d[..., 2]


class _Within:
    """Nearest-neighbour queries against a point set that keep only points within eps by open3d's test."""

    def __init__(self, points: np.ndarray, eps: float):
        self.points = points
        self.e2 = float(eps) * float(eps)
        self.bound = float(eps) * (1 + 1e-9)  # candidates: a hair beyond eps, then the exact test
        self.sure = float(eps) * (1 - 1e-9)  # a tree distance below this passes open3d's test too
        self.tree = NearTree(points)

    def knn(self, q: np.ndarray, k: int) -> np.ndarray:
        """(len(q), k) indices of the k nearest points within eps, -1 where there are fewer.

        Only the candidates whose tree distance lies within a relative 1e-9 of eps are re-tested with open3d's
        expression: the tree's float64 distance and that expression both err by ~1e-16 relative, so one below
        ``sure`` is within eps by either (the same indices as testing all, without gathering every neighbour)."""
        n = len(self.points)
        dist, idx = self.tree.query(q, k=k, distance_upper_bound=self.bound)
        idx = np.asarray(idx, dtype=np.int64).reshape(len(q), k)
        found = idx < n
        check = found & ~(np.asarray(dist).reshape(len(q), k) < self.sure)
        if check.any():
            r, c = np.nonzero(check)
            found[r, c] = _sq_dist(self.points[idx[r, c]], q[r]) < self.e2
        return np.where(found, idx, -1)


def _exact_pairs(points: np.ndarray, eps: float) -> tuple[np.ndarray, np.ndarray]:
    """All pairs i < j within eps by open3d's test."""
    pairs = cKDTree(points).query_pairs(float(eps) * (1 + 1e-9), output_type="ndarray")
    i, j = pairs[:, 0].astype(np.int64), pairs[:, 1].astype(np.int64)
    keep = _sq_dist(points[i], points[j]) < float(eps) * float(eps)
    return i[keep], j[keep]


def _components(n: int, i: np.ndarray, j: np.ndarray) -> tuple[int, np.ndarray]:
    """Connected components of n nodes joined by the edges (i, j).

    The CSR arrays are built here (a stable sort of the edges by row) and handed over in the float64 that
    ``connected_components`` works in, so scipy neither converts a COO matrix (duplicate summing, index sorting)
    nor copies the data: the same graph, half the time (measured on the 499 calls of a kitchen_1_t1
    ConceptGraphs episode: 0.29 s -> 0.13 s, the same labels)."""
    i = np.asarray(i, dtype=np.int64)
    order = np.argsort(i, kind="stable")
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(i, minlength=n), out=indptr[1:])
    g = csr_matrix((np.ones(len(i)), np.asarray(j, dtype=np.int64)[order], indptr), shape=(n, n))
    return connected_components(g, directed=False)


def _merge_touching(core_pts: np.ndarray, comp: np.ndarray, k: int, eps: float) -> tuple[int, np.ndarray]:
    """Merge components while a core point of one is within eps of a core point of another: each component's
    points against the others' nearest, the touching pairs joined, again until none touch."""
    while k > 1:
        a, b = [], []
        for c in range(k):
            inside = comp == c
            hit = _Within(core_pts[~inside], eps).knn(core_pts[inside], 1)[:, 0]
            touching = np.unique(comp[~inside][hit[hit >= 0]])
            a += [c] * len(touching)
            b += touching.tolist()
        if not a:
            break
        k, joined = _components(k, np.array(a, dtype=np.int64), np.array(b, dtype=np.int64))
        comp = joined[comp]
    return k, comp


def _rank_by_first(comp: np.ndarray, k: int, index: np.ndarray, n: int) -> np.ndarray:
    """Cluster numbers: components ordered by their lowest point index (``index[m]`` is member m's)."""
    first = np.full(k, n, dtype=np.int64)
    np.minimum.at(first, comp, index)
    rank = np.empty(k, dtype=np.int64)
    rank[np.argsort(first, kind="stable")] = np.arange(k)
    return rank[comp]


def _numbering(core: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(the core points' indices, each point's number among the core points or -1)."""
    ci = np.flatnonzero(core)
    at = np.full(len(core), -1, dtype=np.int64)
    at[ci] = np.arange(len(ci))
    return ci, at


def _labels_from_pairs(pts: np.ndarray, core: np.ndarray, eps: float) -> np.ndarray:
    """The general path: clusters and border points from every neighbour pair."""
    n = len(pts)
    labels = np.full(n, -1, dtype=np.int64)
    i, j = _exact_pairs(pts, eps)
    both = core[i] & core[j]
    ci, at = _numbering(core)
    k, comp = _components(len(ci), at[i[both]], at[j[both]])
    labels[ci] = _rank_by_first(comp, k, ci, n)
    border = np.full(n, np.iinfo(np.int64).max)
    for a, b in ((i, j), (j, i)):
        m = core[a] & ~core[b]
        np.minimum.at(border, b[m], labels[a[m]])
    reached = ~core & (border < np.iinfo(np.int64).max)
    labels[reached] = border[reached]
    return labels


def dbscan_labels(points: np.ndarray, eps: float, min_points: int) -> np.ndarray:
    """(N,) cluster labels, -1 for noise: what open3d's ``cluster_dbscan(eps, min_points)`` returns."""
    pts = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
    n = len(pts)
    labels = np.full(n, -1, dtype=np.int64)
    if n == 0 or min_points > n:
        return labels
    nearest = _Within(pts, eps).knn(pts, max(int(min_points), 1))
    core = (nearest >= 0).sum(axis=1) >= min_points
    if not core.any():
        return labels
    ci, at = _numbering(core)
    nb = nearest[ci]
    edge = (nb >= 0) & core[np.maximum(nb, 0)]
    rows = np.broadcast_to(np.arange(len(ci))[:, None], nb.shape)
    k, comp = _components(len(ci), rows[edge], at[nb[edge]])
    if k > MAX_MERGE_COMPONENTS:
        return _labels_from_pairs(pts, core, eps)
    k, comp = _merge_touching(pts[ci], comp, k, eps)
    labels[ci] = _rank_by_first(comp, k, ci, n)
    rest = np.flatnonzero(~core)
    for r in range(k):  # border points: the first cluster with a core point within reach
        if len(rest) == 0:
            break
        hit = _Within(pts[ci[labels[ci] == r]], eps).knn(pts[rest], 1)[:, 0] >= 0
        labels[rest[hit]] = r
        rest = rest[~hit]
    return labels
