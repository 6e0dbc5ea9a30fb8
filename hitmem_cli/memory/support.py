"""Support score between a carried instance and a carrier (paper, "Carrier-Carried Edges").

    S_support(carrier, obj) = 0.35 R_p + 0.35 R_c + 0.2 R_v + 0.1 S_h        (weights w1..w4, sum 1; paper values)

An edge carrier -> obj is made for the carrier with the largest S when that S > theta_sup (0.5).
Everything is computed from the two world-frame point clouds (z up), never from simulator ids.

Notation. O = object points (N, 3), C = carrier points (M, 3). Constants (``SupportParams`` defaults):
q_b = 0.05, tau_up = 0.03 m, sigma_p = 0.05 m, delta_hull = 0.02 m, r_v = 0.05 m, dz_v = 0.05 m,
bin = 0.025 m, n_min = 8, rho = 2.0, top_band = 0.02 m, sigma_h = 0.03 m.

* Object bottom  z_b = quantile_{q_b}(O_z)   (a low quantile, not the minimum, so one noisy depth point does not
  move it).
* Carrier support levels L(C): the heights of the carrier's horizontal surfaces. Slice C_z into bins of
  b_z = max(bin, v) over [min C_z, max C_z] (v = the carrier's voxel); count_b = the number of distinct xy cells
  (size b_z) occupied by the points of bin b, i.e. the horizontal area the slice covers. A vertical panel covers
  only a line of cells per slice however many point layers fall in it (so voxel-grid aliasing makes no false
  peaks), a board covers its whole area. Bin b is a level when count_b >= max(n_min, rho * bg_b) and it is a
  local maximum (count_b >= count_{b-1}, count_b > count_{b+1}), where bg_b = median of the counts in bins
  b-5..b-2 and b+2..b+5 (the histogram mirrored at its ends): the local background that vertical surfaces lay
  down. Its height is the mean z of the points in bins b-1..b+1. Boards (table top, interior shelf, cabinet floor,
  bookshelf boards, sofa seat) stand out of the walls around them. The carrier's top, mean z of the points within
  top_band of quantile_0.99(C_z), is always a level (the top of a carrier supports things even when nothing else
  peaks, e.g. a table seen only from above). Levels closer than b_z are merged.
* Horizontal coverage  R_c = (1/N) sum_{o in O} [o_xy inside hull_xy(C) grown by delta_hull]
  (hull_xy = 2-D convex hull of C_xy; the xy bounding box when the hull is degenerate, e.g. a panel seen edge-on).
  The hull, not the points, is used because the carrier points right under an object are always hidden by the
  object itself.
* Spatial proximity  R_p = exp(-max(0, z_b - h*) / sigma_p),  h* = max{ l in L(C) : l <= z_b + tau_up },
  R_p = 0 when no level is at or below the object or when R_c = 0 (the object is not over the carrier at all).
  h* is a *level* and not the nearest point below so that "in" receptacles work: a cup inside a cabinet rests on an
  interior shelf of which only the front strip may be visible; the strip still makes the level, and the walls
  (vertical, no peak) do not pretend to be support; tau_up tolerates noise and a slightly sunken bottom estimate.
* Vertical support  R_v = (1/N) sum_{o in O} [exists c in C : |c_xy - o_xy| <= r_v and
  z_b - dz_v <= c_z <= z_b + tau_up]: the fraction of the object that has carrier surface right around and just
  below its bottom (a nearest-neighbour tree on those carrier points' xy). Wide objects score lower here because
  the surface under their middle is hidden; that is why this term only weighs 0.2.
* Height consistency  S_h = exp(-(min_{l in L(C)} |z_b - l| / sigma_h)^2), 0 when L(C) is empty: the bottom sits at
  one of the carrier's support heights (a book on a shelf board, a cup on an interior shelf).

Hanging (an adaptation: the paper's terms assume objects resting on top). A towel over a towel-holder bar rests on
nothing below it. When the object reaches at least ``hang_min_drop`` below a carrier level h_t within
[z_t - hang_band, z_t + tau_up] of its top z_t = quantile_0.95(O_z), the four terms are evaluated at the top
instead: R_p = exp(-|z_t - h_t| / sigma_p), R_v over the object's points within dz_v of z_t (carrier points within
r_v in xy, z in [h_t - dz_v, z_t + tau_up]), S_h = exp(-((z_t - h_t) / sigma_h)^2), R_c unchanged; S is the larger
of the resting and the hanging score.

Consequences the tests check: a cup on a table scores ~1; a cup inside a walled cabinet on a partly hidden shelf
scores >= 0.7; a cup floating 0.5 m above a table scores 0.35 (R_c only: R_p = e^-10, R_v = 0, S_h ~ 0) and stays
unassigned; an object beside (not over) a carrier scores <= w_v + w_h = 0.3. Hence carriers whose xy box does not
overlap the object's can be skipped without changing the result whenever theta_sup >= w_v + w_h.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from hitmem_cli.memory.fusion import NearTree, bounds


@dataclass(frozen=True)
class SupportParams:
    """Constants of the support score (see the module docstring for where each enters)."""

    w_p: float = 0.35  # omega_1, proximity (paper)
    w_c: float = 0.35  # omega_2, horizontal coverage (paper)
    w_v: float = 0.20  # omega_3, vertical support (paper)
    w_h: float = 0.10  # omega_4, height consistency (paper)
    bottom_quantile: float = 0.05  # q_b: object bottom = this quantile of its z
    tau_up: float = 0.03  # m, a support surface may lie this far above the estimated bottom
    sigma_p: float = 0.05  # m, proximity length scale
    hull_tol: float = 0.02  # m, delta_hull: hull grown by this before the inside test
    r_v: float = 0.05  # m, xy radius of the vertical-support test (about two voxels)
    dz_v: float = 0.05  # m, depth of the band below the bottom that counts as support
    level_bin: float = 0.025  # m, z-histogram bin for level detection (at least the carrier's voxel)
    level_min_pts: int = 8  # n_min
    level_peak_ratio: float = 2.0  # rho: a level has >= rho x the local background bin count
    level_window: int = 5  # bins each side that make the local background (the 3 central bins excluded)
    top_band: float = 0.02  # m, band under the carrier's top quantile that forms the top level
    sigma_h: float = 0.03  # m, height consistency length scale
    max_object_points: int = 512  # object points are subsampled to this for speed (the terms are means)
    top_quantile: float = 0.95  # hanging: object top z_t = this quantile of its z
    hang_band: float = 0.06  # m, hanging: a level this far below the object's top (to tau_up above) holds it
    hang_min_drop: float = 0.1  # m, hanging: the object must reach at least this far below that level

    def __post_init__(self) -> None:
        w = (self.w_p, self.w_c, self.w_v, self.w_h)
        if any(x < 0 for x in w) or abs(sum(w) - 1.0) > 1e-6:
            raise ValueError(f"support weights must be >= 0 and sum to 1, got {w}")


@dataclass(frozen=True)
class SupportTerms:
    """The four terms, their weighted sum, and the support height used (nan when none)."""

    r_p: float
    r_c: float
    r_v: float
    s_h: float
    score: float
    support_height: float
    z_bottom: float


class CarrierGeometry:
    """What the score needs from a carrier, computed once per carrier point set and cached by the memory.

    Holds the points sorted by z (a z band is then a searchsorted slice), the grown xy hull as half-planes, and the
    support levels.
    """

    def __init__(self, points: np.ndarray, params: SupportParams | None = None, voxel_m: float = 0.0):
        p = params or SupportParams()
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        if len(pts) == 0:
            raise ValueError("a carrier needs at least one point")
        order = np.argsort(pts[:, 2], kind="stable")
        self.points = pts[order]
        self.z = self.points[:, 2]
        self.lo, self.hi = bounds(pts)
        self.hull_eq = _hull_halfplanes(self.points[:, :2], self.lo[:2], self.hi[:2])  # (H, 3): a x + b y + c <= 0
        self.levels = support_levels(self.z, p, voxel_m, self.points[:, :2])

    def inside_hull(self, xy: np.ndarray, tol: float) -> np.ndarray:
        """(K,) bool: xy inside the hull grown by tol (unit-normal half-planes make the offset a distance)."""
        return np.all(xy @ self.hull_eq[:, :2].T + self.hull_eq[:, 2] <= tol, axis=1)

    def band(self, z_lo: float, z_hi: float) -> np.ndarray:
        """Carrier points with z_lo <= z <= z_hi."""
        i0 = int(np.searchsorted(self.z, z_lo, side="left"))
        i1 = int(np.searchsorted(self.z, z_hi, side="right"))
        return self.points[i0:i1]


def _hull_halfplanes(xy: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    try:
        if len(xy) >= 3:
            return ConvexHull(xy).equations.copy()
    except (QhullError, ValueError):
        pass  # collinear / too few points (a panel seen edge-on): fall back to the xy box
    # axis-aligned box as four unit half-planes: -x + lo_x <= 0, x - hi_x <= 0, ...
    return np.array([[-1.0, 0.0, lo[0]], [1.0, 0.0, -hi[0]], [0.0, -1.0, lo[1]], [0.0, 1.0, -hi[1]]], dtype=np.float64)


def support_levels(
    z: np.ndarray, params: SupportParams | None = None, voxel_m: float = 0.0, xy: np.ndarray | None = None
) -> np.ndarray:
    """Sorted heights of the horizontal surfaces of a carrier (see the module docstring).

    With ``xy`` (the points' xy, same order as z) a slice counts distinct xy cells; without, points."""
    p = params or SupportParams()
    z = np.asarray(z, dtype=np.float64).ravel()
    if len(z) == 0:
        return np.zeros(0)
    bz = max(p.level_bin, float(voxel_m))
    z0 = float(z.min())
    nb = max(1, int(np.ceil((float(z.max()) - z0) / bz)) + 1)
    idx = np.minimum(((z - z0) / bz).astype(np.int64), nb - 1)
    sums = np.bincount(idx, weights=z, minlength=nb)
    npts = np.bincount(idx, minlength=nb).astype(np.float64)
    if xy is None:
        counts = npts
    else:  # distinct xy cells per slice: horizontal area, not point count
        c = np.floor(np.asarray(xy, dtype=np.float64).reshape(-1, 2) / bz).astype(np.int64)
        c -= c.min(axis=0)
        ny = int(c[:, 1].max()) + 1
        key = (idx * (int(c[:, 0].max()) + 1) + c[:, 0]) * ny + c[:, 1]
        ukey = np.unique(key)
        counts = np.bincount(ukey // ((int(c[:, 0].max()) + 1) * ny), minlength=nb).astype(np.float64)
    w = int(p.level_window)
    padded = np.pad(counts, w, mode="reflect") if nb > 1 else np.full(2 * w + 1, counts[0])  # mirror the ends
    win = np.lib.stride_tricks.sliding_window_view(padded, 2 * w + 1)  # (nb, 2w+1), centre at column w
    bg = np.median(np.concatenate([win[:, : w - 1], win[:, w + 2 :]], axis=1), axis=1)
    left = np.concatenate([[-1.0], counts[:-1]])
    right = np.concatenate([counts[1:], [-1.0]])
    need = np.maximum(float(p.level_min_pts), p.level_peak_ratio * bg)
    peaks = np.flatnonzero((counts >= need) & (counts >= left) & (counts > right))
    levels = []
    for b in peaks:
        s, e = max(b - 1, 0), min(b + 2, nb)
        levels.append(sums[s:e].sum() / npts[s:e].sum())
    zt = float(np.quantile(z, 0.99))
    levels.append(float(z[z >= zt - p.top_band].mean()))  # the top always supports
    lv = np.sort(np.asarray(levels))
    # merge levels closer than one bin (a peak next to the top level is the same surface)
    keep = np.concatenate([[True], np.diff(lv) > bz])
    return lv[keep]


def support_terms(
    object_points: np.ndarray, carrier: CarrierGeometry | np.ndarray, params: SupportParams | None = None
) -> SupportTerms:
    """All four terms and S for one (object, carrier) pair; vectorised (numpy + one nearest-neighbour tree)."""
    p = params or SupportParams()
    geom = carrier if isinstance(carrier, CarrierGeometry) else CarrierGeometry(carrier, p)
    obj = np.asarray(object_points, dtype=np.float64).reshape(-1, 3)
    if len(obj) == 0:
        return SupportTerms(0.0, 0.0, 0.0, 0.0, 0.0, float("nan"), float("nan"))
    if len(obj) > p.max_object_points:  # the terms are fractions: a spread subsample estimates them
        idx = (((np.arange(p.max_object_points) * 0.6180339887498949) % 1.0) * len(obj)).astype(np.int64)
        obj = obj[idx]
    z_b = float(np.quantile(obj[:, 2], p.bottom_quantile))
    xy = obj[:, :2]

    r_c = float(geom.inside_hull(xy, p.hull_tol).mean())

    lv = geom.levels
    below = lv[lv <= z_b + p.tau_up]
    if r_c > 0.0 and len(below):
        h = float(below.max())
        r_p = float(np.exp(-max(0.0, z_b - h) / p.sigma_p))
    else:
        h, r_p = float("nan"), 0.0

    band = geom.band(z_b - p.dz_v, z_b + p.tau_up)
    if len(band):  # only carrier points within r_v of the object's xy box can count: keep the tree small
        lo, hi = xy.min(axis=0) - p.r_v, xy.max(axis=0) + p.r_v
        band = band[np.all((band[:, :2] >= lo) & (band[:, :2] <= hi), axis=1)]
    if len(band):
        d, _ = NearTree(band[:, :2]).query(xy, k=1, distance_upper_bound=p.r_v)
        r_v = float(np.isfinite(d).mean())
    else:
        r_v = 0.0

    s_h = float(np.exp(-((np.abs(lv - z_b).min() / p.sigma_h) ** 2))) if len(lv) else 0.0
    score = p.w_p * r_p + p.w_c * r_c + p.w_v * r_v + p.w_h * s_h
    rest = SupportTerms(r_p, r_c, r_v, s_h, float(score), h, z_b)
    hang = _hanging_terms(obj, geom, r_c, p) if r_c > 0.0 else None
    return hang if hang is not None and hang.score > rest.score else rest


def _hanging_terms(obj: np.ndarray, geom: CarrierGeometry, r_c: float, p: SupportParams) -> SupportTerms | None:
    """The terms for an object draped over a carrier level near its top (module docstring, "Hanging")."""
    z_t = float(np.quantile(obj[:, 2], p.top_quantile))
    z_b = float(np.quantile(obj[:, 2], p.bottom_quantile))
    lv = geom.levels
    held = lv[(lv >= z_t - p.hang_band) & (lv <= z_t + p.tau_up)]
    if not len(held) or z_b > float(held.max()) - p.hang_min_drop:
        return None
    h = float(held.max())
    r_p = float(np.exp(-abs(z_t - h) / p.sigma_p))
    top = obj[obj[:, 2] >= z_t - p.dz_v, :2]
    band = geom.band(h - p.dz_v, z_t + p.tau_up)
    r_v = 0.0
    if len(band) and len(top):
        d, _ = NearTree(band[:, :2]).query(top, k=1, distance_upper_bound=p.r_v)
        r_v = float(np.isfinite(d).mean())
    s_h = float(np.exp(-(((z_t - h) / p.sigma_h) ** 2)))
    score = p.w_p * r_p + p.w_c * r_c + p.w_v * r_v + p.w_h * s_h
    return SupportTerms(r_p, r_c, r_v, s_h, float(score), h, z_b)


def support_score(
    object_points: np.ndarray, carrier: CarrierGeometry | np.ndarray, params: SupportParams | None = None
) -> float:
    """S_support = 0.35 R_p + 0.35 R_c + 0.2 R_v + 0.1 S_h for one object point cloud over one carrier."""
    return support_terms(object_points, carrier, params).score
