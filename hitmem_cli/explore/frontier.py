"""Frontier-based pre-exploration from the ego's own depth frames (DESIGN.md, episode step 2).

The explorer is on the ego's side of the honesty line: it sees only what a robot has, frame by frame (z-depth,
intrinsics, the camera pose, its own pose on the 0.25 m agent grid) and acts through ordinary ego actions
(``RotateLeft`` / ``RotateRight``, ``LookUp`` / ``LookDown``, ``GoToPosition``). It never reads the simulator's
scene, grid or catalogue; ``hitmem_cli.sim.navigation`` is used only as pure geometry (the ``OccupancyGrid`` type
of the derived navigation grid) and ``hitmem_cli.sim.actions`` only for the ``Action`` record.

Pieces:

- :class:`EgoMap`: a 2-D occupancy grid (default 0.05 m cells; unknown / free / occupied) the ego builds from its
  depth frames. Each frame is back-projected on a pixel subsample; points in the obstacle height band mark
  occupied cells; floor points, the stretch of each camera ray that runs lower than 0.25 m, and the ego's own
  footprint mark free cells. Occupancy is sticky (an occupied cell stays occupied whatever is seen past it). The
  map grows as the ego sees further. Derived from it: the navigation grid at the 0.25 m agent grid (a point is
  free if the agent's disc is known free) and the covered free area.
- :func:`frontiers`: free cells next to unknown ones, clustered (8-connected) with ``scipy.ndimage.label``.
- :class:`FrontierExplorer`: look all around at the start (camera tilted down to see the floor at its feet), then
  repeatedly go to the frontier with the best size / (steps + 1) score (to the cheapest point within 1.5 m
  that has a clear line to it, not to the frontier itself) and look around there where unknown space is in
  view, until no useful frontier is left or the step budget is spent, then return to the start pose.
  Deterministic for a given scene and start pose.
- :func:`coverage`: for evaluation, the fraction of given navigable points the ego map marks free (the caller gets
  the points from the simulator; the explorer never does).

Frames: world x east, y north, z up (metres); headings in degrees counter-clockwise from +x; camera frame x right,
y up, looking along -z, so pixel (u, v) at depth d back-projects to
``cam_pos + cam_rot @ [(u + 0.5 - cx) d / fx, -(v + 0.5 - cy) d / fy, -d]``.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from ..sim.actions import Action
from ..sim.navigation import OccupancyGrid

UNKNOWN, FREE, OCCUPIED = 0, 1, 2
AGENT_STEP_M = 0.25
AGENT_RADIUS_M = 0.2
_HEADINGS = (0, 90, 180, 270)
_DELTA = ((1, 0), (0, 1), (-1, 0), (0, -1))  # MoveAhead per heading index, as in sim.navigation
_EPS = 1e-9


# ---------------------------------------------------------------------------------------------------------------
# the ego map
# ---------------------------------------------------------------------------------------------------------------


class EgoMap:
    """2-D occupancy grid built from depth frames; cell (i, j) is centred at ``(x0 + i*cell_m, y0 + j*cell_m)``.

    ``x0`` / ``y0`` are multiples of the agent grid step, so every agent grid point is a cell centre. Counters per
    cell: obstacle hits, floor hits and ray passes; a cell is OCCUPIED with ``occ_min_hits`` obstacle hits, else
    FREE if a floor point or a ray reached it, else UNKNOWN. Counters count frames (several hits of one cell in
    one frame count once). Parameters:

    cell_m: cell size; agent_step_m / cell_m must be a whole number (0.05 and 0.0625 are fine).
    obstacle_band_m: (low, high) world heights whose points are obstacles (the ego cannot pass under a table top
        at 0.75 m, nor does a lintel at 2.1 m block a door).
    floor_tol_m: points with |z| below this are floor.
    max_range_m: depth beyond this is ignored (points and rays).
    stride: pixel subsampling (every stride-th row and column).
    ray_free: also mark free the 2-D projection of the camera rays (one cell short of an obstacle hit), where
        the ray runs lower than ray_free_below_m: nothing taller than that stands in those cells, and the floor
        between sparse floor hits fills in. ``ray_free_below_m=inf`` marks the whole ray (a crude approximation
        that also clears the floor in the shadow behind furniture, under rays that passed above it); without
        ray_free only floor hits are free. Rays are unioned per azimuth bin of ray_bin_rad.
    grow_m: margin added when points fall outside the map.
    wall_band_m: (low, high) world heights whose points mark a cell as wall (:meth:`walls_between`): above the
        tallest furniture (a fridge, 1.8 m) and the human (1.7 m), below the doors' lintels (2.1 m), so only a
        room's walls reach it.
    """

    def __init__(self, cell_m: float = 0.05, *, agent_step_m: float = AGENT_STEP_M,
                 agent_radius_m: float = AGENT_RADIUS_M, obstacle_band_m: tuple[float, float] = (0.05, 1.8),
                 floor_tol_m: float = 0.03, max_range_m: float = 5.0, stride: int = 4,
                 ray_bin_rad: float = 0.005, ray_free: bool = True, ray_free_below_m: float = 0.25,
                 occ_min_hits: int = 1, grow_m: float = 2.0, wall_band_m: tuple[float, float] = (1.9, 2.05)):
        ratio = agent_step_m / cell_m
        if not (cell_m > 0 and abs(ratio - round(ratio)) < 1e-6 and round(ratio) >= 1):
            raise ValueError(f"cell_m must divide agent_step_m={agent_step_m} into whole cells, got {cell_m!r}")
        if int(stride) != stride or stride < 1:
            raise ValueError(f"stride must be a positive integer, got {stride!r}")
        if not ray_bin_rad > 0:
            raise ValueError(f"ray_bin_rad must be positive, got {ray_bin_rad!r}")
        lo, hi = obstacle_band_m
        if not (floor_tol_m < lo < hi):
            raise ValueError(f"need floor_tol_m < obstacle band low < high, got {floor_tol_m}, {obstacle_band_m}")
        self.cell_m = float(cell_m)
        self.agent_step_m = float(agent_step_m)
        self.agent_radius_m = float(agent_radius_m)
        self.ratio = int(round(ratio))
        self.obstacle_band_m = (float(lo), float(hi))
        if not wall_band_m[0] < wall_band_m[1]:
            raise ValueError(f"wall_band_m must be (low, high) with low < high, got {wall_band_m!r}")
        self.wall_band_m = (float(wall_band_m[0]), float(wall_band_m[1]))
        self.floor_tol_m = float(floor_tol_m)
        self.max_range_m = float(max_range_m)
        self.stride = int(stride)
        self.ray_bin_rad = float(ray_bin_rad)
        self.occ_min_hits = int(occ_min_hits)
        self.ray_free = bool(ray_free)
        self.ray_free_below_m = float(ray_free_below_m)
        if not self.ray_free_below_m > 0:
            raise ValueError(f"ray_free_below_m must be positive, got {ray_free_below_m!r}")
        self._grow_cells = max(1, math.ceil(grow_m / agent_step_m)) * self.ratio
        self.x0 = self.y0 = 0.0
        self._occ = self._floor = self._ray = self._wall = None  # uint32 counters, created on the first frame
        self._state: np.ndarray | None = None
        self._dirs: dict = {}
        self.camera_positions: list[np.ndarray] = []
        self.frames = 0

    # ---- geometry -----------------------------------------------------------------------------------------

    @property
    def shape(self) -> tuple[int, int]:
        return (0, 0) if self._occ is None else self._occ.shape

    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        """Index of the cell containing world (x, y) (may be out of bounds)."""
        return (math.floor((x - self.x0) / self.cell_m + 0.5), math.floor((y - self.y0) / self.cell_m + 0.5))

    def center(self, i: int, j: int) -> tuple[float, float]:
        return (self.x0 + i * self.cell_m, self.y0 + j * self.cell_m)

    def in_bounds(self, i: int, j: int) -> bool:
        nx, ny = self.shape
        return 0 <= i < nx and 0 <= j < ny

    def state_at(self, x: float, y: float) -> int:
        i, j = self.cell_of(x, y)
        return int(self.state[i, j]) if self.in_bounds(i, j) else UNKNOWN

    def is_free(self, x: float, y: float) -> bool:
        return self.state_at(x, y) == FREE

    # ---- state --------------------------------------------------------------------------------------------

    @property
    def state(self) -> np.ndarray:
        """int8 (nx, ny): UNKNOWN 0, FREE 1, OCCUPIED 2."""
        if self._state is None:
            if self._occ is None:
                return np.zeros((0, 0), np.int8)
            occ = self._occ >= self.occ_min_hits
            free = ~occ & ((self._floor > 0) | (self._ray > 0))
            st = np.zeros(self._occ.shape, np.int8)
            st[free] = FREE
            st[occ] = OCCUPIED
            self._state = st
        return self._state

    @property
    def free_mask(self) -> np.ndarray:
        return self.state == FREE

    @property
    def occupied_mask(self) -> np.ndarray:
        return self.state == OCCUPIED

    @property
    def unknown_mask(self) -> np.ndarray:
        return self.state == UNKNOWN

    def free_area_m2(self) -> float:
        """Area of the cells known free."""
        return float(np.count_nonzero(self.free_mask)) * self.cell_m ** 2

    def occupied_fraction(self, xmin: float, ymin: float, xmax: float, ymax: float) -> float:
        """Fraction of the cells centred inside the rectangle that are occupied (0 if none is in the map)."""
        st = self.state
        if st.size == 0:
            return 0.0
        i0, j0 = (max(0, math.ceil((v - o) / self.cell_m - _EPS)) for v, o in ((xmin, self.x0), (ymin, self.y0)))
        i1 = min(st.shape[0] - 1, math.floor((xmax - self.x0) / self.cell_m + _EPS))
        j1 = min(st.shape[1] - 1, math.floor((ymax - self.y0) / self.cell_m + _EPS))
        if i1 < i0 or j1 < j0:
            return 0.0
        return float(np.mean(st[i0:i1 + 1, j0:j1 + 1] == OCCUPIED))

    def nav_grid(self, unknown_is_free: bool = False) -> OccupancyGrid:
        """The agent grid as the ego knows it: a point is free iff every cell centred nearer than the agent
        radius is known free (unknown counts as blocked; with ``unknown_is_free``, only occupied cells block).
        Points every agent_step_m, x0/y0 as the map's."""
        st = self.state
        if st.size == 0:
            return OccupancyGrid(np.zeros((1, 1), bool), self.x0, self.y0, self.agent_step_m)
        rc = self.agent_radius_m / self.cell_m
        k = math.ceil(rc)
        di, dj = np.mgrid[-k:k + 1, -k:k + 1]
        disc = di * di + dj * dj < rc * rc - 1e-6
        blocked = ndimage.binary_dilation(st == OCCUPIED if unknown_is_free else st != FREE, structure=disc,
                                          border_value=1)
        return OccupancyGrid(~blocked[::self.ratio, ::self.ratio], self.x0, self.y0, self.agent_step_m)

    # ---- updates ------------------------------------------------------------------------------------------

    def _pixel_dirs(self, shape, K) -> tuple[np.ndarray, tuple[slice, slice]]:
        """Camera-frame ray directions (z = -1) of the subsampled pixels, and the subsampling slices."""
        key = (shape, tuple(np.round(np.asarray(K, float).ravel(), 6)), self.stride)
        if key not in self._dirs:
            h, w = shape
            s = self.stride
            v, u = np.mgrid[s // 2:h:s, s // 2:w:s]
            fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
            dirs = np.stack([(u + 0.5 - cx) / fx, -(v + 0.5 - cy) / fy, -np.ones(u.shape)], -1).reshape(-1, 3)
            self._dirs[key] = (dirs, (slice(s // 2, h, s), slice(s // 2, w, s)))
        return self._dirs[key]

    def _ensure(self, xs: np.ndarray, ys: np.ndarray) -> None:
        """Grow (or create) the arrays so that every (x, y) falls in the map."""
        g = self._grow_cells
        if self._occ is None:
            step = self.agent_step_m
            self.x0 = math.floor((float(xs.min()) - g * self.cell_m) / step) * step
            self.y0 = math.floor((float(ys.min()) - g * self.cell_m) / step) * step
            nx = int(np.ceil((xs.max() - self.x0) / self.cell_m)) + g + 1
            ny = int(np.ceil((ys.max() - self.y0) / self.cell_m)) + g + 1
            nx, ny = (-(-n // self.ratio) * self.ratio for n in (nx, ny))
            self._occ, self._floor, self._ray, self._wall = (np.zeros((nx, ny), np.uint32) for _ in range(4))
            return
        nx, ny = self._occ.shape
        i = np.floor((xs - self.x0) / self.cell_m + 0.5)
        j = np.floor((ys - self.y0) / self.cell_m + 0.5)
        lo_i, hi_i, lo_j, hi_j = i.min(), i.max(), j.min(), j.max()
        pad = [[0, 0], [0, 0]]
        for axis, (lo, hi, n) in enumerate(((lo_i, hi_i, nx), (lo_j, hi_j, ny))):
            if lo < 0:
                pad[axis][0] = int(-(-(-lo + g) // self.ratio) * self.ratio)
            if hi >= n:
                pad[axis][1] = int(-(-(hi - n + 1 + g) // self.ratio) * self.ratio)
        if any(p for pp in pad for p in pp):
            self._occ, self._floor, self._ray, self._wall = (np.pad(a, pad) for a in (self._occ, self._floor, self._ray,
                                                                                     self._wall))
            self.x0 -= pad[0][0] * self.cell_m
            self.y0 -= pad[1][0] * self.cell_m

    def _flat(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Flat indices of the cells holding the points; points outside the map are dropped."""
        i = np.floor((x - self.x0) / self.cell_m + 0.5).astype(np.int64)
        j = np.floor((y - self.y0) / self.cell_m + 0.5).astype(np.int64)
        nx, ny = self._occ.shape
        inside = (i >= 0) & (i < nx) & (j >= 0) & (j < ny)
        if not inside.all():
            i, j = i[inside], j[inside]
        return i * ny + j

    @staticmethod
    def _add(arr: np.ndarray, flat: np.ndarray) -> None:
        """One more frame with a hit in each listed cell (repeats within a frame count once)."""
        if flat.size:
            arr.reshape(-1)[flat] += 1

    def update(self, frame) -> None:
        """Add one Frame-like observation (needs ``depth``, ``intrinsics``, ``cam_pos``, ``cam_rot``)."""
        depth = np.asarray(frame.depth)
        K = np.asarray(frame.intrinsics, float)
        pos = np.asarray(frame.cam_pos, float).reshape(3)
        R = np.asarray(frame.cam_rot, float).reshape(3, 3)
        dirs, sl = self._pixel_dirs(depth.shape, K)
        d = depth[sl].ravel().astype(np.float64)
        ok = (d > 0) & (d <= self.max_range_m)
        pts = pos + (dirs[ok] * d[ok, None]) @ R.T
        z = pts[:, 2]
        lo, hi = self.obstacle_band_m
        floor = np.abs(z) < self.floor_tol_m
        obst = (z >= lo) & (z <= hi)
        self.camera_positions.append(pos.copy())
        self.frames += 1
        self._state = None
        if not pts.size:
            self._ensure(pos[:1], pos[1:2])
            return
        self._ensure(np.append(pts[:, 0], pos[0]), np.append(pts[:, 1], pos[1]))
        self._add(self._occ, self._flat(pts[obst, 0], pts[obst, 1]))
        self._add(self._floor, self._flat(pts[floor, 0], pts[floor, 1]))
        wall = (z >= self.wall_band_m[0]) & (z <= self.wall_band_m[1])
        self._add(self._wall, self._flat(pts[wall, 0], pts[wall, 1]))
        if not self.ray_free:
            return
        # rays: the stretch of each camera ray that runs lower than ray_free_below_m (nothing taller stands
        # there), one cell short of an obstacle hit; unioned on a polar grid (azimuth bins x radial steps)
        # around the camera, then marked in the map
        H = pos[2]
        h = self.ray_free_below_m
        sel = z <= min(h, hi)
        if not sel.any():
            return
        vec = pts[sel, :2] - pos[:2]
        zp = z[sel]
        length = np.hypot(vec[:, 0], vec[:, 1])
        with np.errstate(divide="ignore", invalid="ignore"):
            start = np.where(zp < H, length * (H - h) / (H - zp), 0.0) if math.isfinite(h) else np.zeros_like(zp)
        start = np.maximum(start, 0.0)
        stop = np.where(floor[sel], length, length - self.cell_m)
        ok = stop > start
        if not ok.any():
            return
        vec, start, stop = vec[ok], start[ok], stop[ok]
        ds = 0.75 * self.cell_m
        # each subsampled ray stands for a pixel block stride / f rad wide: spread it over the bins it spans
        spread = self.stride / float(min(K[0, 0], K[1, 1]))
        q = max(1, math.ceil(spread / self.ray_bin_rad))
        offs = (np.arange(q) - (q - 1) / 2) * (spread / q)
        fwd = -R[:2, 2]  # azimuths relative to the view direction keep the bins compact (no wrap at +-pi)
        base = math.atan2(fwd[1], fwd[0]) if np.hypot(*fwd) > 1e-6 else 0.0
        rel = np.arctan2(vec[:, 1], vec[:, 0]) - base
        rel = (rel + np.pi) % (2 * np.pi) - np.pi
        az = np.floor((rel[:, None] + offs) / self.ray_bin_rad).astype(np.int64).ravel()
        start, stop = np.repeat(start, q), np.repeat(stop, q)
        a0 = int(az.min())
        r0 = np.floor(start / ds).astype(np.int64)
        r1 = np.floor(stop / ds).astype(np.int64) + 1
        na, nr = int(az.max()) - a0 + 1, int(r1.max()) + 1
        row = (az - a0) * nr
        diff = np.bincount(row + r0, minlength=na * nr) - np.bincount(row + r1, minlength=na * nr)
        bi, ri = np.nonzero(np.cumsum(diff.reshape(na, nr), axis=1) > 0)
        ang = base + (bi + a0 + 0.5) * self.ray_bin_rad
        rad = ri * ds
        self._add(self._ray, self._flat(pos[0] + np.cos(ang) * rad, pos[1] + np.sin(ang) * rad))

    def mark_free_disc(self, x: float, y: float, radius_m: float) -> None:
        """Mark the cells centred within radius_m of (x, y) free (the ego's own footprint where it stands)."""
        self._ensure(np.array([x - radius_m, x + radius_m]), np.array([y - radius_m, y + radius_m]))
        i0, j0 = self.cell_of(x, y)
        k = math.ceil(radius_m / self.cell_m)
        di, dj = np.mgrid[-k:k + 1, -k:k + 1]
        i, j = i0 + di, j0 + dj
        cx, cy = self.x0 + i * self.cell_m, self.y0 + j * self.cell_m
        inside = (cx - x) ** 2 + (cy - y) ** 2 <= radius_m ** 2 + _EPS
        self._add(self._floor, (i * self._occ.shape[1] + j)[inside])
        self._state = None

    # ---- visibility (for choosing where to look) -------------------------------------------------------------

    def walls_between(self, points: np.ndarray, target: np.ndarray, box_lo: np.ndarray,
                      box_hi: np.ndarray) -> np.ndarray:
        """For each (x, y) in ``points`` (N, 2): whether the straight line to ``target`` (x, y) crosses a cell
        seen as wall (``wall_band_m``) outside the box box_lo..box_hi (its x, y; the thing looked at, against its
        wall). A wall never seen counts as no wall."""
        pts = np.asarray(points, float).reshape(-1, 2)
        if self._wall is None or not pts.size:
            return np.zeros(len(pts), bool)
        t = np.asarray(target, float)[:2]
        n = max(2, int(math.ceil(float(np.hypot(*(pts - t).T).max()) / (0.5 * self.cell_m))) + 1)
        s = np.linspace(0.0, 1.0, n)
        xs = pts[:, :1] + (t[0] - pts[:, :1]) * s
        ys = pts[:, 1:] + (t[1] - pts[:, 1:]) * s
        i = np.floor((xs - self.x0) / self.cell_m + 0.5).astype(np.int64)
        j = np.floor((ys - self.y0) / self.cell_m + 0.5).astype(np.int64)
        nx, ny = self._wall.shape
        inside = (i >= 0) & (i < nx) & (j >= 0) & (j < ny)
        wall = np.where(inside, self._wall[np.clip(i, 0, nx - 1), np.clip(j, 0, ny - 1)] > 0, False)
        lo, hi = np.asarray(box_lo, float), np.asarray(box_hi, float)
        in_box = (xs >= lo[0]) & (xs <= hi[0]) & (ys >= lo[1]) & (ys <= hi[1])
        return (wall & ~in_box).any(axis=1)

    def view_gain(self, x: float, y: float, heading_deg: float, *, fov_deg: float = 90.0, range_m: float = 3.0,
                  min_range_m: float = 0.3, n_rays: int = 46) -> int:
        """How many unknown cells a view from (x, y) along heading would reach: 2-D rays over the map, stopped
        by the first occupied cell, counting the distinct unknown cells between min_range_m and range_m."""
        st = self.state
        if st.size == 0:
            return 0
        ang = np.deg2rad(heading_deg + np.linspace(-fov_deg / 2, fov_deg / 2, n_rays))
        s = np.arange(0.0, range_m, 0.8 * self.cell_m)
        px = x + np.cos(ang)[:, None] * s[None, :]
        py = y + np.sin(ang)[:, None] * s[None, :]
        i = np.floor((px - self.x0) / self.cell_m + 0.5).astype(np.int64)
        j = np.floor((py - self.y0) / self.cell_m + 0.5).astype(np.int64)
        inside = (i >= 0) & (i < st.shape[0]) & (j >= 0) & (j < st.shape[1])
        cell = np.where(inside, st[np.clip(i, 0, st.shape[0] - 1), np.clip(j, 0, st.shape[1] - 1)], UNKNOWN)
        open_ = np.cumsum(cell == OCCUPIED, axis=1) == 0
        count = open_ & (cell == UNKNOWN) & inside & (s[None, :] >= min_range_m)
        if not count.any():
            return 0
        return int(np.unique(i[count] * st.shape[1] + j[count]).size)


# ---------------------------------------------------------------------------------------------------------------
# frontiers
# ---------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Frontier:
    """One cluster of frontier cells: centroid (x, y) in metres, size in cells, cells (N, 2) world centres."""

    centroid: tuple[float, float]
    size: int
    cells: np.ndarray = field(repr=False)


def frontiers(ego_map: EgoMap, min_cells: int = 1) -> list[Frontier]:
    """Free cells with a 4-neighbour unknown (outside the map counts as unknown), 8-connected into clusters of at
    least ``min_cells``; sorted by size (largest first), then centroid."""
    st = ego_map.state
    if st.size == 0:
        return []
    unknown = np.pad(st == UNKNOWN, 1, constant_values=True)
    near = unknown[:-2, 1:-1] | unknown[2:, 1:-1] | unknown[1:-1, :-2] | unknown[1:-1, 2:]
    mask = (st == FREE) & near
    labels, n = ndimage.label(mask, structure=np.ones((3, 3), bool))
    if n == 0:
        return []
    idx = np.argwhere(mask)
    lab = labels[mask]  # same (row-major) order as argwhere
    order = np.argsort(lab, kind="stable")
    idx, lab = idx[order], lab[order]
    splits = np.flatnonzero(np.diff(lab)) + 1
    out = []
    for cells in np.split(idx, splits):
        if len(cells) < min_cells:
            continue
        xy = np.column_stack([ego_map.x0 + cells[:, 0] * ego_map.cell_m, ego_map.y0 + cells[:, 1] * ego_map.cell_m])
        c = xy.mean(axis=0)
        out.append(Frontier((float(c[0]), float(c[1])), int(len(cells)), xy))
    out.sort(key=lambda f: (-f.size, round(f.centroid[0], 6), round(f.centroid[1], 6)))
    return out


def coverage(ego_map: EgoMap, navigable_cells_world: Iterable[tuple[float, float]]) -> float:
    """Fraction of the given navigable points (world (x, y)) that the ego map marks free (for evaluation: the
    caller takes the points from the simulator)."""
    pts = [tuple(map(float, p)) for p in navigable_cells_world]
    if not pts:
        raise ValueError("coverage needs at least one navigable point")
    return sum(ego_map.is_free(x, y) for x, y in pts) / len(pts)


def nav_coverage(ego_map: EgoMap, navigable_cells_world: Iterable[tuple[float, float]]) -> float:
    """Like :func:`coverage`, on the derived navigation grid (the agent's disc known free)."""
    pts = [tuple(map(float, p)) for p in navigable_cells_world]
    if not pts:
        raise ValueError("nav_coverage needs at least one navigable point")
    grid = ego_map.nav_grid()
    return sum(grid.is_free(*grid.cell_of(x, y)) for x, y in pts) / len(pts)


# ---------------------------------------------------------------------------------------------------------------
# the explorer
# ---------------------------------------------------------------------------------------------------------------


@dataclass
class ExplorationResult:
    """What one pre-exploration did.

    steps: ego low-level steps, return to the start included (from ``env.log.ego_steps``);
    explore_steps / return_steps: the two parts; path: the ego's (x, y) after every frame, consecutive repeats
    dropped; poses: (x, y, heading, horizon) of every frame; targets: GoToPosition goals reached, failed_targets
    those that failed; start_pose / end_pose; stop_reason: "no frontier" or "budget"; frames: observations seen.
    """

    steps: int
    explore_steps: int
    return_steps: int
    path: list[tuple[float, float]]
    poses: list[tuple[float, float, int, float]]
    ego_map: EgoMap
    targets: list[tuple[float, float]]
    failed_targets: list[tuple[float, float]]
    start_pose: tuple[float, float, int, float]
    end_pose: tuple[float, float, int, float]
    stop_reason: str
    frames: int

    @property
    def returned(self) -> bool:
        """True if the ego ended on its start pose (position, heading, horizon)."""
        return _same_pose(self.start_pose, self.end_pose)

    @property
    def free_area_m2(self) -> float:
        return self.ego_map.free_area_m2()

    def coverage(self, navigable_cells_world) -> float:
        return coverage(self.ego_map, navigable_cells_world)

    def nav_coverage(self, navigable_cells_world) -> float:
        return nav_coverage(self.ego_map, navigable_cells_world)


def _same_pose(a, b) -> bool:
    return (abs(a[0] - b[0]) < 1e-6 and abs(a[1] - b[1]) < 1e-6 and int(round(a[2])) % 360 == int(round(b[2])) % 360
            and abs(a[3] - b[3]) < 1e-6)


def _heading_index(h: float) -> int:
    return int(round(float(h) / 90.0)) % 4


def _rotation_plan(h: int, wanted: set[int]) -> list[str]:
    """Fewest RotateLeft/RotateRight steps from heading index h that face every heading index in ``wanted``."""
    if not wanted:
        return []
    best = None
    for L in range(4):
        for R in range(4 - L):
            seen = {(h + k) % 4 for k in range(1, L + 1)} | {(h - k) % 4 for k in range(1, R + 1)}
            if not wanted <= seen:
                continue
            for left_first in (True, False):
                if left_first:
                    seq = ["RotateLeft"] * L + ["RotateRight"] * (L + R if R else 0)
                else:
                    seq = ["RotateRight"] * R + ["RotateLeft"] * (R + L if L else 0)
                key = (len(seq), seq[0] != "RotateLeft")  # ties: turn left first
                if best is None or key < best[0]:
                    best = (key, seq)
    return best[1] if best else []


class FrontierExplorer:
    """Frontier-based pre-exploration through ordinary ego actions, from the env's current state.

    max_steps: ego-step budget for exploring (the return to the start pose comes on top); min_frontier_cells: smaller
    frontier clusters are ignored; rng: None (default) breaks score ties by coordinates; a seed or
    ``np.random.Generator`` breaks them at random, reproducibly. Keyword options: cell_m (ego map cell),
    horizon_deg (camera tilt while exploring, + looks down), start_horizon_deg (tilt of the first, full
    look-around at the start: 60 sees the floor at the ego's feet), view_range_m / min_gain_cells (a heading is
    looked at if the 2-D view from there reaches that many unknown cells), max_target_dist_m (a frontier is
    visited from an agent grid point at most this far from its centroid), view_dist_m (the frontier is looked at
    from the cheapest reachable point this near its centroid with a clear line to it; 0: from the point nearest the
    centroid), map_kwargs (more EgoMap options).
    """

    def __init__(self, max_steps: int = 200, min_frontier_cells: int = 16, rng=None, *, cell_m: float = 0.05,
                 horizon_deg: float = 30.0, start_horizon_deg: float = 60.0, view_range_m: float = 3.0,
                 min_gain_cells: int = 40, max_target_dist_m: float = 2.5, view_dist_m: float = 1.5,
                 map_kwargs: dict | None = None):
        if max_steps < 0:
            raise ValueError(f"max_steps must be >= 0, got {max_steps}")
        self.max_steps = int(max_steps)
        self.min_frontier_cells = int(min_frontier_cells)
        self.rng = np.random.default_rng(rng) if rng is not None and not isinstance(rng, np.random.Generator) \
            else rng
        self.cell_m = float(cell_m)
        self.horizon_deg = float(horizon_deg)
        self.start_horizon_deg = float(start_horizon_deg)
        self.view_range_m = float(view_range_m)
        self.min_gain_cells = int(min_gain_cells)
        self.max_target_dist_m = float(max_target_dist_m)
        self.view_dist_m = float(view_dist_m)
        self.map_kwargs = dict(map_kwargs or {})

    # ---- the run --------------------------------------------------------------------------------------------

    def run(self, env, *, on_frame: Callable | None = None) -> ExplorationResult:
        """Explore from the env's current state and come back to the start pose.

        ``on_frame(obs)`` is called for the current observation first, then for every observation of every
        action (``info["frames"]``), in order, so a memory can be built from the same stream.
        """
        self._env, self._on_frame = env, on_frame
        obs = env.last_observation
        if obs is None:
            obs, _ = env.reset()
        self._map = EgoMap(self.cell_m, **self.map_kwargs)
        self._poses: list = []
        self._t0 = env.log.ego_steps
        self._consume([obs])
        start = tuple(obs.ego_pose)
        targets, failed = [], []
        attempted = {self._grid_key(start[0], start[1])}
        self._abandoned = np.zeros(0, np.int64)  # world keys of frontier cells already looked at

        # look all around with the camera tilted down to the floor at the ego's feet (at the travel tilt the
        # floor nearer than about 0.4 m is out of view), then tilt to the travel horizon and look where useful
        self._tilt(self.start_horizon_deg)
        self._look_around(force=True)
        self._tilt(self.horizon_deg)
        self._look_around(force=False)

        stop = "no frontier"
        while True:
            if self._used() >= self.max_steps:
                stop = "budget"
                break
            choice = self._choose(attempted)
            if choice is None:
                stop = "no frontier" if self._last_choice_reason != "budget" else "budget"
                break
            (tx, ty), heading, front = choice
            attempted.add(self._grid_key(tx, ty))
            ok = self._act(Action("GoToPosition", position=(tx, ty), heading_deg=heading))
            attempted.add(self._grid_key(self._pose[0], self._pose[1]))
            if ok:
                targets.append((tx, ty))
                self._look_around(force=False)
            else:
                failed.append((tx, ty))
            # one visit per frontier: what is still unknown there after the visit cannot be seen from where the
            # ego can stand (behind or under furniture), or the target was unreachable
            self._abandon(front)
        explore_steps = self._used()

        # back to the start pose (a no-op GoToPosition would still cost a step)
        if not _same_pose(self._pose, start):
            self._act(Action("GoToPosition", position=(start[0], start[1]), heading_deg=start[2],
                             horizon_deg=start[3]))
        steps = self._used()
        path = []
        for p in self._poses:
            xy = (float(p[0]), float(p[1]))
            if not path or path[-1] != xy:
                path.append(xy)
        return ExplorationResult(steps=steps, explore_steps=explore_steps, return_steps=steps - explore_steps,
                                 path=path, poses=list(self._poses), ego_map=self._map, targets=targets,
                                 failed_targets=failed, start_pose=start, end_pose=tuple(self._pose),
                                 stop_reason=stop, frames=len(self._poses))

    # ---- helpers --------------------------------------------------------------------------------------------

    def _used(self) -> int:
        return self._env.log.ego_steps - self._t0

    @property
    def _pose(self):
        return self._poses[-1]

    def _grid_key(self, x: float, y: float) -> tuple[int, int]:
        return (round(x / AGENT_STEP_M), round(y / AGENT_STEP_M))

    def _consume(self, frames) -> None:
        for f in frames:
            self._map.update(f)
            self._map.mark_free_disc(f.ego_pose[0], f.ego_pose[1], AGENT_RADIUS_M)  # the ego stands there
            self._poses.append(tuple(f.ego_pose))
            if self._on_frame is not None:
                self._on_frame(f)

    def _act(self, action: Action) -> bool:
        _, _, _, _, info = self._env.step(action)
        self._consume(info["frames"])
        return bool(info["success"])

    def _tilt(self, horizon: float) -> None:
        while abs(self._pose[3] - horizon) > 1e-6 and self._used() < self.max_steps:
            if not self._act(Action("LookDown" if horizon > self._pose[3] else "LookUp")):
                return

    def _look_around(self, force: bool) -> None:
        """Rotate in place to face the headings worth a look (all four when forced), fewest steps first."""
        seen = {_heading_index(self._pose[2])}
        while self._used() < self.max_steps:
            x, y, h = self._pose[0], self._pose[1], _heading_index(self._pose[2])
            seen.add(h)
            wanted = {a for a in range(4) if a not in seen
                      and (force or self._map.view_gain(x, y, _HEADINGS[a], range_m=self.view_range_m)
                           >= self.min_gain_cells)}
            seq = _rotation_plan(h, wanted)
            if not seq:
                return
            if not self._act(Action(seq[0])):
                return

    def _keys(self, cells: np.ndarray) -> np.ndarray:
        k = np.round(np.asarray(cells, float) / self.cell_m).astype(np.int64) + (1 << 20)
        return (k[:, 0] << 21) | k[:, 1]

    def _abandon(self, front: Frontier) -> None:
        """Remember the frontier's cells (and their 8 neighbours) as looked at."""
        off = np.array([(a, b) for a in (-1, 0, 1) for b in (-1, 0, 1)], float) * self.cell_m
        cells = (front.cells[:, None, :] + off[None, :, :]).reshape(-1, 2)
        self._abandoned = np.union1d(self._abandoned, self._keys(cells))

    def _choose(self, attempted: set) -> tuple[tuple[float, float], int, Frontier] | None:
        """The best (target point, heading, frontier): frontier size / (steps there + 1), within the remaining
        budget, over frontiers not yet visited (at most half their cells looked at before)."""
        self._last_choice_reason = "no frontier"
        fronts = [f for f in frontiers(self._map, self.min_frontier_cells)
                  if np.mean(np.isin(self._keys(f.cells), self._abandoned)) < 0.5]
        if not fronts:
            return None
        grid = self._map.nav_grid()
        x, y, h = self._pose[0], self._pose[1], _heading_index(self._pose[2])
        dist = step_field(grid, grid.cell_of(x, y), h)
        reach = np.isfinite(dist.min(axis=2))
        for key in attempted:
            c = grid.cell_of(key[0] * AGENT_STEP_M, key[1] * AGENT_STEP_M)
            if grid.in_bounds(*c):
                reach[c] = False
        if not reach.any():
            return None
        cells = np.argwhere(reach)
        pts = np.column_stack([grid.x0 + cells[:, 0] * grid.step_m, grid.y0 + cells[:, 1] * grid.step_m])
        remaining = self.max_steps - self._used()
        scored = []
        reach_cost = dist.min(axis=2)[cells[:, 0], cells[:, 1]]
        for f in fronts:
            d = np.round(np.hypot(pts[:, 0] - f.centroid[0], pts[:, 1] - f.centroid[1]), 6)
            k = int(np.lexsort((pts[:, 1], pts[:, 0], d))[0])
            if d[k] > self.max_target_dist_m:
                continue
            k = self._view_point(pts, d, reach_cost, f, k)
            ci, cj = cells[k]
            tx, ty = float(pts[k, 0]), float(pts[k, 1])
            heading = self._facing(tx, ty, f)
            cost = float(dist[ci, cj, heading])
            if cost > remaining:
                self._last_choice_reason = "budget"
                continue
            tie = float(self.rng.random()) if self.rng is not None else 0.0
            scored.append((-f.size / (cost + 1.0), tie, round(tx, 6), round(ty, 6), heading, len(scored), f))
        if not scored:
            return None
        best = min(scored, key=lambda t: t[:6])
        return (best[2], best[3]), _HEADINGS[best[4]], best[6]

    def _view_point(self, pts: np.ndarray, d: np.ndarray, cost: np.ndarray, f: Frontier, nearest: int) -> int:
        """Where to look at frontier ``f`` from: the cheapest reachable point within view_dist_m of its centroid
        whose straight line to the centroid crosses no occupied cell (ties: nearer the centroid, then coordinates);
        the point nearest the centroid where none qualifies or view_dist_m is 0."""
        near = np.flatnonzero(d <= self.view_dist_m)
        if near.size == 0:
            return nearest
        st = self._map.state
        t = np.linspace(0.0, 1.0, max(2, int(math.ceil(self.view_dist_m / (0.8 * self.cell_m))) + 1))
        px = pts[near, 0, None] + (f.centroid[0] - pts[near, 0, None]) * t[None, :]
        py = pts[near, 1, None] + (f.centroid[1] - pts[near, 1, None]) * t[None, :]
        i = np.clip(np.floor((px - self._map.x0) / self.cell_m + 0.5).astype(np.int64), 0, st.shape[0] - 1)
        j = np.clip(np.floor((py - self._map.y0) / self.cell_m + 0.5).astype(np.int64), 0, st.shape[1] - 1)
        near = near[~(st[i, j] == OCCUPIED).any(axis=1)]
        if near.size == 0:
            return nearest
        return int(near[np.lexsort((pts[near, 1], pts[near, 0], d[near], cost[near]))[0]])

    def _facing(self, tx: float, ty: float, f: Frontier) -> int:
        """Heading index at (tx, ty) towards the frontier: the one whose view reaches most unknown cells, ties
        towards the centroid."""
        ang = math.degrees(math.atan2(f.centroid[1] - ty, f.centroid[0] - tx))
        toward = _heading_index(ang) if math.hypot(f.centroid[0] - tx, f.centroid[1] - ty) > 1e-6 else 0
        gains = [self._map.view_gain(tx, ty, _HEADINGS[a], range_m=self.view_range_m) for a in range(4)]
        return max(range(4), key=lambda a: (gains[a], a == toward, -a))


def step_field(grid: OccupancyGrid, start: tuple[int, int], heading: int) -> np.ndarray:
    """Fewest low-level steps (MoveAhead / RotateLeft / RotateRight) from (start, heading) to every (i, j, heading
    index) over the grid's free points (the start always passable); inf where unreachable."""
    nx, ny = grid.free.shape
    dist = np.full((nx, ny, 4), np.inf)
    passable = grid.free.copy()
    if not grid.in_bounds(*start):
        return dist
    passable[start] = True
    dist[start[0], start[1], heading] = 0
    queue = deque([(start[0], start[1], heading)])
    while queue:
        i, j, a = queue.popleft()
        d = dist[i, j, a] + 1
        di, dj = _DELTA[a]
        nxt = [(i, j, (a + 1) % 4), (i, j, (a + 3) % 4)]
        ii, jj = i + di, j + dj
        if 0 <= ii < nx and 0 <= jj < ny and passable[ii, jj]:
            nxt.append((ii, jj, a))
        for s in nxt:
            if dist[s] > d:
                dist[s] = d
                queue.append(s)
    return dist
