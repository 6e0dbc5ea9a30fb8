"""Continuous memory fusion: bidirectional ICP matching of a new detection against a stored node, and the merge.

Paper: "a Bidirectional ICP matching process requiring both forward and backward alignment scores to pass
thresholds (S_fwd >= sigma_fwd and S_bwd <= sigma_bwd)", sigma_fwd = 0.6, sigma_bwd = 0.3. The paper does not
define the two scores; these are the definitions used here.

Notation. P = the new detection's points, Q = the node's points (world frame), T = the alignment found for P -> Q,
P' = T(P), eps = ``eps_m`` = 0.05 m (two 0.025 m voxels), m = ``bwd_margin_m`` = 0.15 m, c = camera position.

* Forward score (how much of the NEW detection the node explains):
      S_fwd = |{p in P' : min_{q in Q} |p - q| <= eps}| / |P'|
  This is exactly open3d's ICP ``fitness`` of source P -> target Q with max correspondence distance eps.
* Backward score (how much of the NODE the new view should have seen but does not explain):
      R     = {q in Q : q inside AABB(P') grown by m}           the node points in the region the detection claims
      H     = {q in R : q is hidden from c in this frame}      (see below)
      S_bwd = |{q in R \\ H : min_{p in P'} |q - p| > eps}| / max(1, |R \\ H|)
  Hidden: q is outside the camera's view (its pixel is outside the image, or it is behind the camera; the
  detection was cut at the image border there), or the frame's depth image at q's pixel is a hit nearer than
  q's depth - eps (occluded by whatever surface is there). That is a z-buffer test with the frame's depth and
  intrinsics (``FrameOcclusion``). Percepts without a depth image (synthetic ones) use the view frustum of
  ``fov_deg`` = 90 deg and occlusion by detected surfaces only: some point f of this frame's detections (this
  one included) lies on nearly the same camera ray, |u_f - u_q| <= voxel / |f - c| with u = unit direction from
  c, and is nearer the camera, |f - c| < |q - c| - eps.
  Low is good: match iff S_fwd >= 0.6 and S_bwd <= 0.3.

Why these definitions do what the method needs:
* Small object beside or on a big one (a mug or a flat book on a table, a small box against a cabinet): the
  small cloud can be almost fully "explained" by the big one forward (all book points are within eps of the table
  top), which is how one-way ICP swallows small objects. Backward, the table points in the book's region grown by
  m (a ring of table top around it) are mostly farther than eps from the book -> rejected. The table points right
  behind the book, hidden by it from the camera, are left out: the view could not see them. Measured in the
  tests (same embedding for both, so geometry alone decides): a 20 x 15 x 3 cm book on a 1 m box top S_fwd 1.00,
  S_bwd 0.65; a 12 cm cube against its side S_fwd 0.42; a mug (r 4 cm) on a table S_fwd 0.52: all rejected.
* Big new detection vs a small node (the table seen again, the mug node on it): forward fails (most table points are
  far from the mug).
* Re-observation from a new view (a slightly different pose, subsampled, a few mm of depth noise): S_fwd ~ 1, and
  every node point in the region is either explained or hidden behind the newly seen surface -> S_bwd ~ 0, so the
  pair matches even when the new view sees the other side of the object (its old front side is hidden behind the
  newly seen back). Only the region AABB(P') + m is checked and points outside the frustum are left out, so a
  partial view of a table cut by the image border still matches the whole table node.
* An object moved by 1 m: it never gets here (the centroid gate in the memory: |c_P - c_Q| <= 0.5 m + half the
  larger box diagonal; and ICP with max correspondence eps cannot slide it 1 m), so it becomes a new node and the
  stale node stays until retrieval verifies and prunes it.
* Known limit, synthetic percepts only (no depth image): node points occluded by something that is not a
  detection (a wall, an undetected object) count as unexplained; a heavily occluded re-observation may then make
  a duplicate node. The z-buffer test has no such gap.

Alignment T. Camera poses come straight from the renderer (no odometry drift), so the identity is the right
initial guess and ICP only corrects depth-noise-sized offsets. With ``icp_refine = "ambiguous"`` (default) the
scores are first computed at T = I; a pair that passes at identity and would add at most 10% new points
(``icp_novel``; the sampled fraction of new points farther than a voxel from the node) is accepted as is; one that
is far outside (S_fwd < sigma_fwd - band or S_bwd > sigma_bwd + band, band = 0.2) is rejected; the rest (the
ambiguous pairs, and the accepted ones that bring new surface, where alignment decides how clean the merged cloud
is) run open3d point-to-point ICP from identity (max correspondence eps, <= 15 iterations) and are re-scored
under T (the ICP source is a spread subsample of at most 256 new points: the cost of ICP grows with its source).
If an identity match fails after ICP, the identity match is kept.
A transform that moves more than 0.05 m or rotates more than 10 degrees is discarded (T = I): a real
re-observation never needs more, and a big slide means ICP locked onto a neighbouring surface. This keeps ICP
(about 1-3 ms per pair here, 10 ms for 2k vs 2k per REFERENCE.md) off the common path. "always" runs ICP for every
pair that passes the gates, "never" scores at identity only.

Sampling. Both scores are fractions; they are estimated on deterministic subsamples of at most 256 points
(golden-ratio index sequence; the new points for S_fwd, the region R for S_bwd, each queried against a tree over
*all* points of the other cloud, so that coverage within eps is never thinned): binomial standard error <= 0.03,
and the query cost no longer grows with the detection's size (a 3000-point table costs about what a 300-point
cup does).

Merge (after a match): Q <- Q u {p in P' : the voxel of size v holding p holds no point of Q}, v = the node's
voxel (0.025 m). That is concat + voxel downsample in effect (a new point in an occupied voxel adds
nothing), but it keeps the stored points, and their KD-tree, unchanged when a view adds no new surface, which is
the common case. Occupancy is a lookup of packed voxel keys (sorted per node, ``voxel_keys``), not a tree query.
When no sampled point of the forward score lies farther than v from the node (``novel_fraction`` = 0) the view
is taken to add nothing and the merge is skipped (a new patch of 2% of the points escapes 256 samples with
probability 0.6%, and is merged at a later sighting). If |Q| exceeds the cap, the union is voxel-downsampled
(voxel centroids) at v' = v * clip(sqrt(|Q| / cap), 1.05, 1.25), v' growing step by step until it fits (surface
point counts scale about as 1 / voxel^2), and v' is kept as the node's voxel.
Feature: F <- normalise((n F + f) / (n + 1)), n = observations so far (the paper's observation-count-weighted
average).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pykdtree.kdtree import KDTree
from scipy.spatial import cKDTree

_ICP_MODES = ("ambiguous", "always", "never")


@dataclass(frozen=True)
class FusionParams:
    """Thresholds and constants of the bidirectional match (module docstring has the formulas)."""

    sigma_fwd: float = 0.6  # paper: forward score must be >= this
    sigma_bwd: float = 0.3  # paper: backward score must be <= this
    eps_m: float = 0.05  # inlier distance for both scores (two 0.025 m voxels)
    bwd_margin_m: float = 0.15  # the detection's region (AABB) is grown by this for the backward score
    icp_refine: str = "ambiguous"  # "ambiguous" | "always" | "never"
    icp_band: float = 0.2  # how far outside the thresholds identity scores may be and still try ICP
    icp_max_iter: int = 15
    icp_max_points: int = 256  # ICP source = a spread subsample of the new points (cost ~ source size)
    icp_max_shift_m: float = 0.05  # larger ICP translations are discarded (T = I)
    icp_max_rot_deg: float = 10.0  # larger ICP rotations are discarded (T = I)
    icp_novel: float = 0.1  # an identity match that would add more than this fraction of new points is refined
    max_score_points: int = 256  # both scores are estimated on spread subsamples of at most this many points

    def __post_init__(self) -> None:
        if self.icp_refine not in _ICP_MODES:
            raise ValueError(f"icp_refine must be one of {_ICP_MODES}, got {self.icp_refine!r}")
        if not (0.0 <= self.sigma_bwd <= 1.0 and 0.0 <= self.sigma_fwd <= 1.0):
            raise ValueError("sigma_fwd and sigma_bwd are fractions in [0, 1]")
        if self.eps_m <= 0 or self.bwd_margin_m < 0:
            raise ValueError("eps_m must be > 0 and bwd_margin_m >= 0")


@dataclass
class MatchResult:
    """Outcome of one (detection, node) evaluation. ``backward`` is 1.0 when it was not computed (forward
    already hopeless)."""

    forward: float
    backward: float
    accepted: bool
    reason: str  # "match", "forward", "backward"
    icp_ran: bool
    transform: np.ndarray = field(repr=False)  # (4, 4) new -> node alignment actually used
    aligned: np.ndarray = field(repr=False)  # (N, 3) T(P), all points
    novel_fraction: float = 1.0  # sampled new points farther than ``novel_m`` from the node (merge hint)

    @property
    def quality(self) -> float:
        """Used to pick among several accepting nodes: forward - backward."""
        return self.forward - self.backward


def bounds(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(min, max) per axis of (N, 3) points, the same values as ``points.min(axis=0)`` / ``max``, about 10x faster
    (numpy reduces an (N, 3) array along axis 0 with a slow strided loop; along the rows of its transpose it
    does not)."""
    t = np.ascontiguousarray(np.asarray(points).reshape(-1, 3).T)
    return t.min(axis=1), t.max(axis=1)


def in_box(points: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(N,) bool: lo <= p <= hi on every axis (column by column: about 3x faster than a (N, 3) test and a reduce)."""
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    return (x >= lo[0]) & (x <= hi[0]) & (y >= lo[1]) & (y <= hi[1]) & (z >= lo[2]) & (z <= hi[2])


class NearTree:
    """Nearest-neighbour distances to a point set, ``cKDTree.query``'s signature and results (inf and index n
    beyond ``distance_upper_bound``, which is strict) from pykdtree: measured on a 6k-point table and 256 query
    points, 52 vs 110 us a query (9 vs 30 us for 16 points) and 0.4 vs 0.7 ms a build, with the same distances.
    An empty set finds nothing. Which of two equidistant points is returned may differ from cKDTree's, so code
    that uses the indices (FrameOcclusion, DynaMem) keeps cKDTree."""

    __slots__ = ("_tree", "n")

    def __init__(self, points: np.ndarray):
        pts = np.ascontiguousarray(points, dtype=np.float64)
        self.n = len(pts)
        self._tree = KDTree(pts) if self.n else None

    def query(self, q: np.ndarray, k: int = 1, distance_upper_bound: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
        q = np.ascontiguousarray(q, dtype=np.float64)
        if self._tree is None:
            shape = (len(q),) if k == 1 else (len(q), k)
            return np.full(shape, np.inf), np.zeros(shape, dtype=np.intp)
        ub = float(distance_upper_bound)
        return self._tree.query(q, k=k, distance_upper_bound=ub if ub < np.inf else None)


_GOLDEN = 0.6180339887498949


def sample_points(points: np.ndarray, n: int) -> np.ndarray:
    """A deterministic subsample of n points (all when there are no more than n) for estimating fractions.

    Indices follow a golden-ratio (Weyl) sequence: spread over the whole array without locking onto the row
    structure of grid-ordered point sets, which a plain stride would alias with.
    """
    N = len(points)
    if n <= 0 or N <= n:
        return points
    idx = (((np.arange(n) * _GOLDEN) % 1.0) * N).astype(np.int64)
    return points[idx]


class LazyTree:
    """A tree over a point set, built on first use (most detections never need theirs), and its bounds."""

    def __init__(self, points: np.ndarray):
        self.points = points
        self._tree: NearTree | None = None
        self._bounds: tuple[np.ndarray, np.ndarray] | None = None
        self._sample: tuple[int, np.ndarray] | None = None

    def sample(self, n: int) -> np.ndarray:
        """``sample_points(points, n)``, kept for the next candidate node of the same detection."""
        if self._sample is None or self._sample[0] != n:
            self._sample = (n, sample_points(self.points, n))
        return self._sample[1]

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        if self._bounds is None:
            self._bounds = bounds(self.points)
        return self._bounds

    @property
    def tree(self) -> NearTree:
        if self._tree is None:
            self._tree = NearTree(self.points)
        return self._tree


class FrameOcclusion:
    """Which stored points this frame's camera could not have seen: outside its view frustum, or behind a detected
    surface.

    With the frame's depth image and intrinsics (a rendered or sensed frame), a z-buffer test: with
    q_c = R^T (q - c) (R camera-to-world, the camera looks along its -z), z = -q_c.z, pixel
    (col, row) = floor(q_c.x fx / z + cx, -q_c.y fy / z + cy); q is out of view iff z <= 0 or the pixel is outside
    the image, and occluded iff the depth there is a hit nearer than z - eps (whatever surface it is: a wall or an
    undetected object hides points too). O(1) per point, nothing to build.

    Without them (synthetic percepts), from the camera pose and all detection point clouds of one percept.
    Frustum: q is in view iff z > 0 and |q_c.x|, |q_c.y| <= tan(fov / 2) z; ``fov_deg = None`` (or no rotation)
    switches the test off. Occlusion: see the module docstring (only detected surfaces hide points); its direction
    tree is made lazily, only if some backward score needs it.

    ``occlusion = False`` switches the occlusion test off in both (the frustum test stays).
    """

    def __init__(
        self,
        cam_pos: np.ndarray | None,
        point_sets: list[np.ndarray],
        voxel_m: float,
        eps_m: float,
        cam_rot: np.ndarray | None = None,
        fov_deg: float | None = None,
        occlusion: bool = True,
        depth: np.ndarray | None = None,
        intrinsics: np.ndarray | None = None,
    ):
        self.depth = None
        if depth is not None and intrinsics is not None and cam_pos is not None and cam_rot is not None:
            self.depth = np.asarray(depth)  # compared in float64, gathered pixel by pixel (no per-frame copy)
            self.K = np.asarray(intrinsics, dtype=np.float64).reshape(3, 3)
        self.cam = None if cam_pos is None else np.asarray(cam_pos, dtype=np.float64).reshape(3)
        self.rot = None if cam_rot is None else np.asarray(cam_rot, dtype=np.float64).reshape(3, 3)
        self.tan_half = None if fov_deg is None else float(np.tan(np.radians(fov_deg) / 2.0))
        self.occlusion = bool(occlusion)
        self._sets = [np.asarray(s, dtype=np.float64).reshape(-1, 3) for s in point_sets if len(s)]
        self.voxel_m = float(voxel_m)
        self.eps_m = float(eps_m)
        self._tree: cKDTree | None = None
        self._r: np.ndarray | None = None

    def _build(self) -> None:
        pts = np.concatenate(self._sets, axis=0)
        v = pts - self.cam
        r = np.linalg.norm(v, axis=1)
        ok = r > 1e-6
        self._r = r[ok]
        self._alpha = self.voxel_m / self._r  # angular size of an occluding voxel, as a unit-vector chord
        self._tree = cKDTree(v[ok] / self._r[:, None], balanced_tree=False, compact_nodes=False)  # indices used

    def out_of_view(self, q: np.ndarray) -> np.ndarray:
        """(K,) bool: q is outside the camera's view frustum (all False when the frustum is unknown)."""
        if self.cam is None or self.rot is None or self.tan_half is None:
            return np.zeros(len(q), dtype=bool)
        qc = (q - self.cam) @ self.rot  # rows: R^T (q - c)
        depth = -qc[:, 2]
        lim = self.tan_half * depth
        return (depth <= 1e-6) | (np.abs(qc[:, 0]) > lim) | (np.abs(qc[:, 1]) > lim)

    def occluded(self, q: np.ndarray) -> np.ndarray:
        """(K,) bool: q lies behind (by more than eps) a point of this frame on nearly the same camera ray."""
        if self.cam is None or not self.occlusion or not self._sets or len(q) == 0:
            return np.zeros(len(q), dtype=bool)
        if self._tree is None:
            self._build()
        v = q - self.cam
        r = np.maximum(np.linalg.norm(v, axis=1), 1e-6)
        k = min(8, len(self._r))
        d, i = self._tree.query(v / r[:, None], k=k)
        if k == 1:
            d, i = d[:, None], i[:, None]
        occ = (d <= self._alpha[i]) & (self._r[i] < r[:, None] - self.eps_m)
        return occ.any(axis=1)

    def _zbuffer_hidden(self, q: np.ndarray) -> np.ndarray:
        qc = (q - self.cam) @ self.rot
        z = -qc[:, 2]
        h, w = self.depth.shape
        front = z > 1e-6
        zs = np.where(front, z, 1.0)
        col = np.floor(qc[:, 0] * self.K[0, 0] / zs + self.K[0, 2])
        row = np.floor(-qc[:, 1] * self.K[1, 1] / zs + self.K[1, 2])
        inside = front & (col >= 0) & (col < w) & (row >= 0) & (row < h)
        out = ~inside
        if self.occlusion and inside.any():
            d = self.depth[row[inside].astype(np.intp), col[inside].astype(np.intp)].astype(np.float64)
            out[inside] = (d > 0) & (d < z[inside] - self.eps_m)
        return out

    def hidden(self, q: np.ndarray) -> np.ndarray:
        """(K,) bool: the camera could not have seen q in this frame (out of view, or occluded)."""
        q = np.asarray(q, dtype=np.float64).reshape(-1, 3)
        if self.depth is not None:
            return self._zbuffer_hidden(q)
        out = self.out_of_view(q)
        if (~out).any():
            out[~out] = self.occluded(q[~out])
        return out


def voxel_downsample(points: np.ndarray, voxel_m: float) -> np.ndarray:
    """Centroid of the points in each occupied voxel of size voxel_m (deterministic, sorted by voxel key)."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(pts) == 0:
        return pts
    k = np.floor(pts / voxel_m).astype(np.int64)
    k -= bounds(k)[0]
    dims = bounds(k)[1] + 1
    key = (k[:, 0] * dims[1] + k[:, 1]) * dims[2] + k[:, 2]
    _, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
    inv = inv.ravel()
    out = np.stack([np.bincount(inv, weights=pts[:, j], minlength=len(cnt)) for j in range(3)], axis=1)
    return out / cnt[:, None]


def _fraction(flags: np.ndarray) -> float:
    """``float(flags.mean())`` of a bool array (0.0 when empty): the same integer count over the same length,
    without ``mean``'s overhead (about 8 us, and the scores take several per pair)."""
    return np.count_nonzero(flags) / len(flags) if len(flags) else 0.0


def forward_score(points: np.ndarray, node_tree: NearTree, eps_m: float) -> tuple[float, np.ndarray]:
    """S_fwd and the per-point distances to the node (inf beyond eps)."""
    d, _ = node_tree.query(points, k=1, distance_upper_bound=eps_m)
    return _fraction(np.isfinite(d)), d


def backward_score(
    aligned: LazyTree,
    node_points: np.ndarray,
    eps_m: float,
    margin_m: float,
    occlusion: FrameOcclusion | None = None,
    max_points: int = 0,
) -> float:
    """S_bwd: fraction of the node's visible points in the detection's grown AABB that it does not explain.

    ``aligned``: the detection's points (aligned to the node) with their tree; the region is subsampled to
    ``max_points`` (0 = all)."""
    lo, hi = aligned.bounds
    lo, hi = lo - margin_m, hi + margin_m
    region = sample_points(node_points[in_box(node_points, lo, hi)], max_points)
    if len(region) == 0:
        return 0.0
    d, _ = aligned.tree.query(region, k=1, distance_upper_bound=eps_m)
    unexplained = ~np.isfinite(d)
    n_considered = len(region)
    if occlusion is not None and unexplained.any():
        hid = occlusion.hidden(region[unexplained])  # only unexplained points can change the score
        n_hidden = int(hid.sum())
        n_considered -= n_hidden
        n_unexplained = int(unexplained.sum()) - n_hidden
    else:
        n_unexplained = int(unexplained.sum())
    return n_unexplained / max(1, n_considered)


_o3d = None


def _open3d():
    global _o3d
    if _o3d is None:  # imported on first ICP: most runs and tests never need it, and it is slow to import
        import open3d

        _o3d = open3d
    return _o3d


def icp_transform(new_points: np.ndarray, node_points: np.ndarray, eps_m: float, max_iter: int) -> np.ndarray:
    """open3d point-to-point ICP new -> node from the identity, max correspondence distance eps; (4, 4)."""
    o3d = _open3d()
    reg = o3d.pipelines.registration
    # open3d wants writable float64 buffers; perception hands out read-only arrays
    src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.array(new_points, dtype=np.float64)))
    tgt = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.array(node_points, dtype=np.float64)))
    res = reg.registration_icp(
        src,
        tgt,
        eps_m,
        np.eye(4),
        reg.TransformationEstimationPointToPoint(),
        reg.ICPConvergenceCriteria(max_iteration=int(max_iter)),
    )
    return np.asarray(res.transformation, dtype=np.float64)


def _small_enough(T: np.ndarray, max_shift: float, max_rot_deg: float) -> bool:
    shift = float(np.linalg.norm(T[:3, 3]))
    cos_a = np.clip((np.trace(T[:3, :3]) - 1.0) / 2.0, -1.0, 1.0)
    return shift <= max_shift and np.degrees(np.arccos(cos_a)) <= max_rot_deg


_EYE4 = np.eye(4)
_EYE4.flags.writeable = False  # the transform of every identity match (shared: read-only)


def bidirectional_match(
    new_points: np.ndarray,
    node_points: np.ndarray,
    node_tree: NearTree,
    params: FusionParams,
    occlusion: FrameOcclusion | None = None,
    new_tree: LazyTree | None = None,
    novel_m: float = 0.025,
) -> MatchResult:
    """Score one detection against one node (see the module docstring) and decide.

    ``new_tree`` (optional, shared by the candidates of one detection) must be a ``LazyTree`` over ``new_points``;
    ``novel_m`` is the node's voxel, used only for the merge hint ``novel_fraction``.
    """
    p = params
    P = np.asarray(new_points, dtype=np.float64).reshape(-1, 3)
    occ = occlusion
    n_s = p.max_score_points
    lazy = new_tree if new_tree is not None else LazyTree(P)
    eye = _EYE4
    floor_f = p.sigma_fwd - (p.icp_band if p.icp_refine == "ambiguous" else 0.0)

    def scores(aligned: np.ndarray, tree: LazyTree) -> tuple[float, float, float]:
        f, d = forward_score(tree.sample(n_s), node_tree, p.eps_m)  # tree is over aligned
        novel = _fraction(~(d <= novel_m)) if len(d) else 1.0
        if f < floor_f:
            return f, 1.0, novel  # hopeless forward: skip the backward work
        b = backward_score(tree, node_points, p.eps_m, p.bwd_margin_m, occ, n_s)
        return f, b, novel

    def verdict(f: float, b: float, nov: float, T: np.ndarray, aligned: np.ndarray, ran: bool) -> MatchResult:
        ok_f, ok_b = f >= p.sigma_fwd, b <= p.sigma_bwd
        reason = "match" if ok_f and ok_b else ("forward" if not ok_f else "backward")
        return MatchResult(f, b, ok_f and ok_b, reason, ran, T, aligned, nov)

    if p.icp_refine == "never":
        f, b, nov = scores(P, lazy)
        return verdict(f, b, nov, eye, P, False)
    at_identity: MatchResult | None = None
    if p.icp_refine == "ambiguous":
        f0, b0, nov0 = scores(P, lazy)
        at_identity = verdict(f0, b0, nov0, eye, P, False)
        if at_identity.accepted and nov0 <= p.icp_novel:
            return at_identity  # aligned and adds (almost) nothing: ICP could only confirm
        if not at_identity.accepted and (f0 < p.sigma_fwd - p.icp_band or b0 > p.sigma_bwd + p.icp_band):
            return at_identity  # far outside: a few cm of alignment cannot rescue it
    T = icp_transform(sample_points(P, p.icp_max_points), node_points, p.eps_m, p.icp_max_iter)
    if not _small_enough(T, p.icp_max_shift_m, p.icp_max_rot_deg):
        T = eye
    if T is eye and at_identity is not None:  # the transform was discarded: the identity scores stand
        at_identity.icp_ran = True
        return at_identity
    if T is eye:
        aligned, tree = P, lazy
    else:
        aligned = P @ T[:3, :3].T + T[:3, 3]
        tree = LazyTree(aligned)
    f, b, nov = scores(aligned, tree)
    refined = verdict(f, b, nov, T, aligned, True)
    if at_identity is not None and at_identity.accepted and not refined.accepted:
        at_identity.icp_ran = True  # ICP made it worse (locked onto something else): keep the identity match
        return at_identity
    return refined


_KEY_BITS = 21
_KEY_OFF = 1 << (_KEY_BITS - 1)  # voxel coordinates in [-2^20, 2^20): +-26 km at 2.5 cm


def voxel_keys(points: np.ndarray, voxel_m: float) -> np.ndarray:
    """One int64 per point: its voxel (floor(p / voxel_m) per axis) packed into 3 x 21 bits."""
    k = np.clip(np.floor(points / voxel_m), -_KEY_OFF, _KEY_OFF - 1).astype(np.int64) + _KEY_OFF
    return (k[:, 0] << (2 * _KEY_BITS)) | (k[:, 1] << _KEY_BITS) | k[:, 2]


def merge_points(
    node_points: np.ndarray, node_keys: np.ndarray | None, aligned: np.ndarray, voxel_m: float, cap: int
) -> tuple[np.ndarray, float, int, np.ndarray]:
    """Union of the node's points and the new points in voxels the node does not occupy yet, capped.

    ``node_keys``: the sorted unique ``voxel_keys`` of ``node_points`` at ``voxel_m`` (None: the node is empty).
    Returns (points, voxel actually used, number of points added before capping, the sorted unique keys of the
    returned points).
    """
    keys = voxel_keys(aligned, voxel_m)
    novel = aligned
    if node_keys is not None and len(node_keys):
        at = np.minimum(np.searchsorted(node_keys, keys), len(node_keys) - 1)
        empty = node_keys[at] != keys
        keys, novel = keys[empty], aligned[empty]
    if len(novel) == 0:
        return node_points, voxel_m, 0, node_keys
    new_keys = np.unique(keys)
    if node_keys is None or len(node_points) == 0:
        pts, all_keys = novel, new_keys
    else:
        # the new keys are not in node_keys: insert them in order (a union without re-sorting)
        pts = np.concatenate([node_points, novel], axis=0)
        all_keys = np.insert(node_keys, np.searchsorted(node_keys, new_keys), new_keys)
    v = voxel_m
    if len(pts) > cap:
        union = pts
        while len(pts) > cap:  # gentle steps: thin double-sided panels collapse faster than 1 / voxel^2
            v *= min(1.25, max(1.05, float(np.sqrt(len(pts) / cap))))
            pts = voxel_downsample(union, v)
        all_keys = np.unique(voxel_keys(pts, v))
    return pts, v, len(novel), all_keys


def fuse_feature(feature: np.ndarray, n_obs: int, new: np.ndarray) -> np.ndarray:
    """F <- normalise((n F + f) / (n + 1)) as float32 unit vector."""
    f = (float(n_obs) * feature.astype(np.float64) + np.asarray(new, dtype=np.float64)) / (n_obs + 1.0)
    nrm = float(np.linalg.norm(f))
    return (f / nrm if nrm > 0 else f).astype(np.float32)
