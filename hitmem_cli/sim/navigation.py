"""Grid navigation: which floor points an agent may stand on, and the shortest action plans between them.

Agents live on an AI2-THOR-like grid: points every ``step_m`` (0.25 m) and four headings in degrees
counter-clockwise from +x (0 = +x east, 90 = +y north, 180 = -x, 270 = -y). The low-level actions are
``MoveAhead`` (one point forward), ``RotateLeft`` (+90) and ``RotateRight`` (-90); each costs one step.

This module knows only geometry: rectangles for rooms, door openings and furniture footprints, and the
agent's radius. It does not import or query the simulator; callers turn scene state into :class:`Rect` s and
cells, and turn the returned action names into simulator commands.

Conventions:

- Grid point (i, j) sits at ``(x0 + i*step_m, y0 + j*step_m)``, with ``x0`` and ``y0`` multiples of step_m.
- Distances are compared with a 1e-9 m tolerance, and touching does not count as a collision: a point exactly
  agent_radius_m from a wall or a piece of furniture is free.
- The start cell of a plan is always passable (the agent stands on it), even if it is blocked or not free.
"""

from __future__ import annotations

import heapq
import math
import operator
from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from itertools import count, permutations

import numpy as np

HEADINGS = (0, 90, 180, 270)
ACTIONS = ("MoveAhead", "RotateLeft", "RotateRight")

_EPS = 1e-9
_DELTA = ((1, 0), (0, 1), (-1, 0), (0, -1))  # grid step of MoveAhead per heading index (0, 90, 180, 270)

Cell = tuple[int, int]


@dataclass(frozen=True)
class Rect:
    """A closed axis-aligned rectangle in world metres (a room, a door opening or a furniture footprint)."""

    xmin: float
    ymin: float
    xmax: float
    ymax: float

    def __post_init__(self):
        if not (self.xmin <= self.xmax and self.ymin <= self.ymax):
            raise ValueError(f"Rect needs xmin <= xmax and ymin <= ymax, got {self}")


def _as_rect(r) -> Rect:
    return r if isinstance(r, Rect) else Rect(*r)


def _inside_any(X, Y, rects: list[Rect], margin: float) -> np.ndarray:
    """Points of (X, Y) inside some rectangle shrunk by ``margin`` on every side."""
    out = np.zeros(X.shape, bool)
    for r in rects:
        out |= ((X >= r.xmin + margin - _EPS) & (X <= r.xmax - margin + _EPS)
                & (Y >= r.ymin + margin - _EPS) & (Y <= r.ymax - margin + _EPS))
    return out


def _as_cell(c, what: str) -> Cell:
    try:
        i, j = c
        return operator.index(i), operator.index(j)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be a cell (i, j) of two integers, got {c!r}") from None


def _heading_index(h, what: str) -> int:
    """0..3 for a heading in degrees that is a multiple of 90 (any multiple: 360 and -90 are fine)."""
    try:
        hf = float(h)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be a heading in degrees, got {h!r}") from None
    if not math.isfinite(hf) or abs(hf - 90.0 * round(hf / 90.0)) > 1e-6:
        raise ValueError(f"{what} must be a multiple of 90 degrees (one of {HEADINGS}), got {h!r}")
    return round(hf / 90.0) % 4


class OccupancyGrid:
    """Free/blocked grid points: ``free[i, j]`` is True where the agent's centre may stand."""

    def __init__(self, free, x0: float = 0.0, y0: float = 0.0, step_m: float = 0.25):
        free = np.array(free, dtype=bool)
        if free.ndim != 2 or free.size == 0:
            raise ValueError(f"free must be a non-empty 2-D array indexed [i, j], got shape {free.shape}")
        if not (math.isfinite(step_m) and step_m > 0):
            raise ValueError(f"step_m must be positive, got {step_m!r}")
        self.free = free
        self.x0, self.y0, self.step_m = float(x0), float(y0), float(step_m)

    @classmethod
    def from_footprints(cls, rooms: Iterable[Rect], obstacles: Iterable[Rect] = (),
                        agent_radius_m: float = 0.2, step_m: float = 0.25,
                        openings: Iterable[Rect] = ()) -> OccupancyGrid:
        """Rasterise rooms, door openings and furniture onto grid points covering the rooms' bounding box.

        A point is free iff (it lies in some room shrunk by agent_radius_m, or in some opening and in some
        room) and the disc of radius agent_radius_m around it does not intersect any obstacle. Openings let
        the agent cross the wall on a boundary two rooms share; opening points outside all rooms stay blocked.
        """
        rooms = [_as_rect(r) for r in rooms]
        obstacles = [_as_rect(r) for r in obstacles]
        openings = [_as_rect(r) for r in openings]
        if not rooms:
            raise ValueError("from_footprints needs at least one room")
        if not (math.isfinite(step_m) and step_m > 0):
            raise ValueError(f"step_m must be positive, got {step_m!r}")
        if not (math.isfinite(agent_radius_m) and agent_radius_m >= 0):
            raise ValueError(f"agent_radius_m must be >= 0, got {agent_radius_m!r}")
        i0 = math.ceil(min(r.xmin for r in rooms) / step_m - _EPS)
        i1 = math.floor(max(r.xmax for r in rooms) / step_m + _EPS)
        j0 = math.ceil(min(r.ymin for r in rooms) / step_m - _EPS)
        j1 = math.floor(max(r.ymax for r in rooms) / step_m + _EPS)
        if i1 < i0 or j1 < j0:
            raise ValueError(f"the rooms' bounding box holds no grid point at step {step_m} m")
        X, Y = np.meshgrid(np.arange(i0, i1 + 1) * step_m, np.arange(j0, j1 + 1) * step_m, indexing="ij")
        r = float(agent_radius_m)
        in_door = _inside_any(X, Y, openings, 0.0) & _inside_any(X, Y, rooms, 0.0)
        free = _inside_any(X, Y, rooms, r) | in_door
        lim = max(r - _EPS, _EPS)  # nearer than this to an obstacle collides (radius 0: inside or on it)
        for ob in obstacles:
            dx = np.maximum(np.maximum(ob.xmin - X, X - ob.xmax), 0.0)
            dy = np.maximum(np.maximum(ob.ymin - Y, Y - ob.ymax), 0.0)
            free &= dx * dx + dy * dy >= lim * lim
        return cls(free, i0 * step_m, j0 * step_m, step_m)

    @property
    def shape(self) -> tuple[int, int]:
        return self.free.shape

    def __repr__(self):
        return (f"OccupancyGrid(shape={self.shape}, x0={self.x0}, y0={self.y0}, step_m={self.step_m}, "
                f"free={int(self.free.sum())})")

    def cell_of(self, x: float, y: float) -> Cell:
        """Indices of the nearest grid point (halves round up); may lie outside the grid, see in_bounds."""
        return (math.floor((x - self.x0) / self.step_m + 0.5), math.floor((y - self.y0) / self.step_m + 0.5))

    def center(self, i: int, j: int) -> tuple[float, float]:
        """World (x, y) of grid point (i, j)."""
        return (self.x0 + i * self.step_m, self.y0 + j * self.step_m)

    def in_bounds(self, i: int, j: int) -> bool:
        return 0 <= i < self.free.shape[0] and 0 <= j < self.free.shape[1]

    def is_free(self, i: int, j: int) -> bool:
        return self.in_bounds(i, j) and bool(self.free[i, j])

    def free_cells(self) -> list[Cell]:
        """All free cells, in increasing (i, j) order."""
        return [(int(i), int(j)) for i, j in np.argwhere(self.free)]

    def nearest_free(self, x: float, y: float, blocked: Iterable[Cell] = ()) -> Cell | None:
        """The free, non-blocked point nearest to world (x, y), ties to the smallest (i, j); None if none."""
        if not (math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"nearest_free needs finite world coordinates, got ({x!r}, {y!r})")
        mask = self._passable(blocked)
        if not mask.any():
            return None
        u, v = (x - self.x0) / self.step_m, (y - self.y0) / self.step_m
        d2 = (np.arange(mask.shape[0])[:, None] - u) ** 2 + (np.arange(mask.shape[1])[None, :] - v) ** 2
        d2 = np.where(mask, np.round(d2, 9), np.inf)  # rounding makes float-noise ties real ties
        i, j = divmod(int(np.argmin(d2)), mask.shape[1])  # argmin takes the first minimum in (i, j) order
        return i, j

    def reachable(self, start_cell: Cell, blocked: Iterable[Cell] = ()) -> set[Cell]:
        """Cells 4-connected to start_cell through free, non-blocked cells (start_cell always included)."""
        s = self._check_cell(start_cell, "start_cell")
        passable = self._passable(blocked)
        passable[s] = True
        nx, ny = passable.shape
        seen = {s}
        queue = deque([s])
        while queue:
            i, j = queue.popleft()
            for di, dj in _DELTA:
                c = (i + di, j + dj)
                if 0 <= c[0] < nx and 0 <= c[1] < ny and passable[c] and c not in seen:
                    seen.add(c)
                    queue.append(c)
        return seen

    def _check_cell(self, cell, what: str = "cell") -> Cell:
        """``cell`` as a pair of ints; ValueError if it is malformed or outside the grid."""
        i, j = _as_cell(cell, what)
        if not self.in_bounds(i, j):
            nx, ny = self.free.shape
            raise ValueError(f"{what} {(i, j)} is outside the grid (i in [0, {nx}), j in [0, {ny}))")
        return i, j

    def _passable(self, blocked: Iterable[Cell]) -> np.ndarray:
        mask = self.free.copy()
        for c in blocked:
            i, j = _as_cell(c, "blocked cell")
            if self.in_bounds(i, j):
                mask[i, j] = False
        return mask


def _turns(a: int, b: int) -> int:
    return min((a - b) % 4, (b - a) % 4)


def _rotation_table() -> np.ndarray:
    """rot[sign(dx) + 1, sign(dy) + 1, heading, goal heading or 4 for any]: the fewest turns that face every
    heading the remaining displacement needs (one must face a direction to move along it), in the best order,
    then the goal heading. Every plan makes at least that many turns, so the bound is admissible."""
    rot = np.zeros((3, 3, 4, 5), dtype=np.int64)
    for sx, sy, a, g in np.ndindex(rot.shape):
        need = [d for d in ({2: 0, 0: 2}.get(sx), {2: 1, 0: 3}.get(sy)) if d is not None]
        ends = [[]] if g == 4 else [[g]]
        rot[sx, sy, a, g] = min(sum(_turns(p, q) for p, q in zip((a, *order), (*order, *end), strict=False))
                                for order in permutations(need) for end in ends)
    return rot


_ROT = _rotation_table()


def _heuristic_table(shape: tuple[int, int], goal_specs: Iterable[tuple[int, int, int]]) -> np.ndarray:
    """h[i, j, heading]: min over goals (gi, gj, goal heading or 4) of Manhattan distance + rotation bound."""
    nx, ny = shape
    I, J = np.arange(nx), np.arange(ny)
    h = np.full((nx, ny, 4), np.iinfo(np.int64).max // 2, dtype=np.int64)
    for gi, gj, g in goal_specs:
        dx, dy = gi - I, gj - J
        rot = _ROT[..., g][np.sign(dx)[:, None] + 1, np.sign(dy)[None, :] + 1]  # (nx, ny, 4)
        np.minimum(h, (np.abs(dx)[:, None] + np.abs(dy)[None, :])[:, :, None] + rot, out=h)
    return h


def _prepare(grid: OccupancyGrid, start, goals, blocked, goal_headings):
    """Validate inputs; states are ints ``(i*ny + j)*4 + heading index``."""
    try:
        si, sj, sh = start
    except (TypeError, ValueError):
        raise ValueError(f"start must be (i, j, heading_deg), got {start!r}") from None
    si, sj = grid._check_cell((si, sj), "start cell")
    a0 = _heading_index(sh, "start heading")
    passable = grid._passable(blocked)
    passable[si, sj] = True
    table, default = {}, 4  # goal heading index per cell; 4 = any heading
    if isinstance(goal_headings, Mapping):
        table = {_as_cell(c, "goal_headings key"): _heading_index(h, f"goal heading for {c}")
                 for c, h in goal_headings.items()}
    elif goal_headings is not None:
        default = _heading_index(goal_headings, "goal_headings")
    if isinstance(goals, (str, bytes)) or not isinstance(goals, Iterable):
        raise ValueError(f"goals must be an iterable of (i, j) cells, got {goals!r}")
    ny = grid.free.shape[1]
    specs, goal_states = [], set()
    for c in dict.fromkeys(_as_cell(c, "goal") for c in goals):  # ordered, de-duplicated
        if grid.in_bounds(*c) and passable[c]:  # other goals can never be reached
            g = table.get(c, default)
            specs.append((c[0], c[1], g))
            base = (c[0] * ny + c[1]) * 4
            goal_states.update(base + a for a in (range(4) if g == 4 else (g,)))
    return (si * ny + sj) * 4 + a0, _move_table(passable), goal_states, specs


def _move_table(passable: np.ndarray) -> list[int]:
    """move[s]: the state MoveAhead leads to from state s; -1 if the cell ahead is off-grid or impassable."""
    nx, ny = passable.shape
    I, J = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    padded = np.zeros((nx + 2, ny + 2), bool)
    padded[1:-1, 1:-1] = passable
    move = np.empty((nx, ny, 4), dtype=np.int64)
    for a, (di, dj) in enumerate(_DELTA):
        ahead = padded[1 + di:nx + 1 + di, 1 + dj:ny + 1 + dj]
        move[..., a] = np.where(ahead, ((I + di) * ny + J + dj) * 4 + a, -1)
    return move.ravel().tolist()


def _successors(s: int, move: list[int]):
    """(action, next state) pairs in ACTIONS order; a next state of -1 means the move is impossible."""
    cell, a = s & ~3, s & 3
    return ("MoveAhead", move[s]), ("RotateLeft", cell | ((a + 1) & 3)), ("RotateRight", cell | ((a + 3) & 3))


def _actions_to(parent: dict, s: int) -> list[str]:
    actions = []
    while parent[s] is not None:
        s, action = parent[s]
        actions.append(action)
    return actions[::-1]


def plan(grid: OccupancyGrid, start, goals: Iterable[Cell], blocked: Iterable[Cell] = (),
         goal_headings: Mapping[Cell, int] | int | None = None) -> list[str] | None:
    """Shortest action list from ``start = (i, j, heading_deg)`` to any goal cell, by A*; None if unreachable.

    ``goal_headings`` (one heading, or a dict cell -> heading; cells missing from it accept any heading) fixes
    the final heading. Blocked cells (other agents...) are impassable; goals that are blocked, not free or out
    of the grid are never reached, except the start cell itself. Returns [] if the start already is a goal.
    """
    s0, move, goal_states, specs = _prepare(grid, start, goals, blocked, goal_headings)
    if s0 in goal_states:
        return []
    if not goal_states:
        return None
    h = _heuristic_table(grid.free.shape, specs).ravel().tolist()
    best = {s0: 0}
    parent = {s0: None}
    tie = count()
    heap = [(h[s0], h[s0], next(tie), s0)]  # (f, h, counter, state): lower f, then deeper, then older
    while heap:
        f, hs, _, s = heapq.heappop(heap)
        gs = f - hs
        if gs > best[s]:
            continue  # stale entry
        if s in goal_states:
            return _actions_to(parent, s)
        for action, t in _successors(s, move):
            if t >= 0 and gs + 1 < best.get(t, math.inf):
                best[t] = gs + 1
                parent[t] = (s, action)
                heapq.heappush(heap, (gs + 1 + h[t], h[t], next(tie), t))
    return None


def bfs_plan(grid: OccupancyGrid, start, goals: Iterable[Cell], blocked: Iterable[Cell] = (),
             goal_headings: Mapping[Cell, int] | int | None = None) -> list[str] | None:
    """Same contract as :func:`plan`, by plain breadth-first search (the reference for tests)."""
    s0, move, goal_states, _ = _prepare(grid, start, goals, blocked, goal_headings)
    if s0 in goal_states:
        return []
    parent = {s0: None}
    queue = deque([s0])
    while queue and goal_states:
        s = queue.popleft()
        for action, t in _successors(s, move):
            if t >= 0 and t not in parent:
                parent[t] = (s, action)
                if t in goal_states:
                    return _actions_to(parent, t)
                queue.append(t)
    return None


def execute(start, actions: Iterable[str]) -> tuple[int, int, int]:
    """Apply actions to ``(i, j, heading_deg)`` as pure geometry, with no collision check; return the end."""
    if isinstance(actions, str):
        raise ValueError(f"actions must be a sequence of action names, not the single string {actions!r}")
    i, j, h = start
    i, j = _as_cell((i, j), "start cell")
    a = _heading_index(h, "start heading")
    for act in actions:
        if act == "MoveAhead":
            i, j = i + _DELTA[a][0], j + _DELTA[a][1]
        elif act == "RotateLeft":
            a = (a + 1) % 4
        elif act == "RotateRight":
            a = (a + 3) % 4
        else:
            raise ValueError(f"unknown action {act!r}; expected one of {ACTIONS}")
    return (i, j, HEADINGS[a])
