"""Tests for hitmem_cli.sim.navigation: occupancy rasterisation; A* plans checked against plain BFS."""

from __future__ import annotations

import random
from collections import deque

import numpy as np
import pytest

from hitmem_cli.sim import navigation as nav
from hitmem_cli.sim.navigation import ACTIONS, HEADINGS, OccupancyGrid, Rect, bfs_plan, execute, plan


def grid_from_ascii(text: str) -> OccupancyGrid:
    """'.' free, '#' blocked; the top line is the highest j (north up), columns are i."""
    rows = [r for r in text.strip().splitlines()]
    ny, nx = len(rows), len(rows[0])
    free = np.zeros((nx, ny), bool)
    for k, row in enumerate(rows):
        assert len(row) == nx
        for i, ch in enumerate(row):
            free[i, ny - 1 - k] = ch == "."
    return OccupancyGrid(free)


def wanted_heading(goal_headings, cell):
    if goal_headings is None:
        return None
    if isinstance(goal_headings, dict):
        return goal_headings.get(cell)
    return goal_headings


def check_plan(grid, start, actions, goals, blocked=(), goal_headings=None):
    """Walk the plan: every cell entered must be in bounds, free and not blocked; the end must meet a goal."""
    assert all(a in ACTIONS for a in actions)
    state = (start[0], start[1], start[2] % 360)
    blocked = set(blocked)
    for a in actions:
        state = execute(state, [a])
        if a == "MoveAhead":
            cell = state[:2]
            assert grid.in_bounds(*cell) and grid.is_free(*cell) and cell not in blocked, (cell, actions)
    cell, heading = state[:2], state[2]
    assert cell in set(goals), (state, goals)
    want = wanted_heading(goal_headings, cell)
    assert want is None or heading == want % 360, (state, want)
    return state


TWO_ROOMS = grid_from_ascii("""
.....#.....
.....#.....
...........
.....#.....
.....#.....
""")  # wall at i = 5 with a door gap at j = 2


def test_hand_made_two_rooms_astar_matches_bfs_and_exact_lengths():
    g = TWO_ROOMS
    assert plan(g, (0, 0, 0), [(3, 0)]) == ["MoveAhead"] * 3
    assert plan(g, (0, 0, 0), [(0, 0)]) == []
    # through the door: (0, 2) facing east to (10, 2): ten moves straight through the gap
    assert plan(g, (0, 2, 0), [(10, 2)]) == ["MoveAhead"] * 10
    # (0, 0) east to (10, 4): 14 moves; the wall forces north, east, north: 3 turns -> 17
    p = plan(g, (0, 0, 0), [(10, 4)])
    assert len(p) == 17 == len(bfs_plan(g, (0, 0, 0), [(10, 4)]))
    check_plan(g, (0, 0, 0), p, [(10, 4)])
    for start in [(0, 0, 0), (4, 4, 90), (2, 1, 180), (4, 0, 270)]:
        for goal in [(6, 0), (10, 4), (6, 2), (9, 3)]:
            a, b = plan(g, start, [goal]), bfs_plan(g, start, [goal])
            assert a is not None and b is not None and len(a) == len(b)
            check_plan(g, start, a, [goal])
    closed = OccupancyGrid(g.free.copy())
    closed.free[5, 2] = False
    assert plan(closed, (0, 0, 0), [(10, 4)]) is None
    assert bfs_plan(closed, (0, 0, 0), [(10, 4)]) is None


def random_grid(rng: random.Random) -> OccupancyGrid:
    nx, ny = rng.randint(1, 10), rng.randint(1, 10)
    free = np.ones((nx, ny), bool)
    for _ in range(rng.randint(0, 5)):
        i0, j0 = rng.randrange(nx), rng.randrange(ny)
        free[i0:i0 + rng.randint(1, 4), j0:j0 + rng.randint(1, 4)] = False
    return OccupancyGrid(free)


def random_case(rng: random.Random):
    g = random_grid(rng)
    nx, ny = g.shape
    cell = lambda: (rng.randrange(nx), rng.randrange(ny))  # noqa: E731
    free = g.free_cells()
    start_cell = rng.choice(free) if free and rng.random() < 0.9 else cell()
    start = (*start_cell, rng.choice(HEADINGS))
    goals = [cell() for _ in range(rng.randint(1, 3))]
    blocked = [cell() for _ in range(rng.randint(0, 3))]
    kind = rng.random()
    if kind < 0.4:
        goal_headings = None
    elif kind < 0.7:
        goal_headings = rng.choice(HEADINGS)
    else:
        goal_headings = {c: rng.choice(HEADINGS) for c in goals if rng.random() < 0.7}
    return g, start, goals, blocked, goal_headings


def test_random_grids_astar_length_equals_bfs():
    rng = random.Random(1234)
    found = unreachable = 0
    for _ in range(400):
        g, start, goals, blocked, gh = random_case(rng)
        a = plan(g, start, goals, blocked=blocked, goal_headings=gh)
        b = bfs_plan(g, start, goals, blocked=blocked, goal_headings=gh)
        if b is None:
            assert a is None, (g.free, start, goals, blocked, gh)
            unreachable += 1
            continue
        assert a is not None and len(a) == len(b), (g.free, start, goals, blocked, gh, a, b)
        check_plan(g, start, a, goals, blocked, gh)
        check_plan(g, start, b, goals, blocked, gh)
        assert plan(g, start, goals, blocked=blocked, goal_headings=gh) == a  # deterministic
        found += 1
    assert found >= 200 and unreachable >= 30, (found, unreachable)


def reverse_bfs_distances(passable: np.ndarray, goal_states: set) -> dict:
    """Exact cost-to-go of every (i, j, heading index) state, by BFS backwards from the goal states."""
    nx, ny = passable.shape
    dist = {s: 0 for s in goal_states}
    queue = deque(goal_states)
    while queue:
        i, j, a = s = queue.popleft()
        preds = [(i, j, (a + 1) % 4), (i, j, (a + 3) % 4)]
        di, dj = nav._DELTA[a]
        if passable[i, j] and 0 <= i - di < nx and 0 <= j - dj < ny:
            preds.append((i - di, j - dj, a))
        for p in preds:
            if p not in dist:
                dist[p] = dist[s] + 1
                queue.append(p)
    return dist


def test_heuristic_is_admissible_everywhere():
    rng = random.Random(7)
    for _ in range(40):
        g = random_grid(rng)
        free = g.free_cells()
        if not free:
            continue
        specs = [(*rng.choice(free), rng.choice([0, 1, 2, 3, 4])) for _ in range(rng.randint(1, 3))]
        goal_states = {(i, j, a) for i, j, k in specs for a in (range(4) if k == 4 else [k])}
        dist = reverse_bfs_distances(g.free, goal_states)
        h = nav._heuristic_table(g.shape, specs)
        for (i, j, a), d in dist.items():
            assert h[i, j, a] <= d, ((i, j, a), specs, g.free)


def test_goal_headings():
    g = OccupancyGrid(np.ones((5, 5), bool))
    assert plan(g, (0, 0, 0), [(0, 0)], goal_headings=90) == ["RotateLeft"]
    assert plan(g, (0, 0, 0), [(0, 0)], goal_headings=270) == ["RotateRight"]
    assert len(plan(g, (0, 0, 0), [(0, 0)], goal_headings=180)) == 2
    assert plan(g, (0, 0, 360), [(0, 0)], goal_headings=0) == []
    # (0, 2) facing north costs 3 (turn, move, move); (2, 0) facing west costs 4 (move, move, turn, turn)
    goals, gh = [(2, 0), (0, 2)], {(2, 0): 180, (0, 2): 90}
    p = plan(g, (0, 0, 0), goals, goal_headings=gh)
    assert len(p) == 3 and check_plan(g, (0, 0, 0), p, goals, goal_headings=gh) == (0, 2, 90)
    # a cell missing from the dict accepts any heading
    p = plan(g, (0, 0, 0), [(2, 0), (0, 2)], goal_headings={(0, 2): 270})
    assert p == ["MoveAhead", "MoveAhead"]
    for gh in [0, 90, 180, 270, {(4, 4): 180}]:
        a = plan(g, (1, 3, 270), [(4, 4)], goal_headings=gh)
        assert len(a) == len(bfs_plan(g, (1, 3, 270), [(4, 4)], goal_headings=gh))
        check_plan(g, (1, 3, 270), a, [(4, 4)], goal_headings=gh)


def test_agent_radius_around_furniture():
    room = Rect(0.0, 0.0, 4.0, 4.0)
    ij = (8, 8)  # the point (2.0, 2.0)

    def free_at(table):
        g = OccupancyGrid.from_footprints([room], [table], agent_radius_m=0.2)
        assert g.center(*ij) == (2.0, 2.0)
        return g.is_free(*ij)

    assert not free_at(Rect(2.1, 1.0, 3.0, 3.0))  # 0.1 m from the table edge
    assert free_at(Rect(2.3, 1.0, 3.0, 3.0))  # 0.3 m
    assert free_at(Rect(2.2, 1.0, 3.0, 3.0))  # exactly the radius: touching is not colliding
    assert not free_at(Rect(1.0, 1.0, 3.0, 3.0))  # inside the table
    assert free_at(Rect(2.15, 2.15, 3.0, 3.0))  # corner 0.21 m away: the agent is a disc, not a square
    assert not free_at(Rect(2.1, 2.1, 3.0, 3.0))  # corner 0.14 m away
    g = OccupancyGrid.from_footprints([room], [Rect(2.1, 1.0, 3.0, 3.0)], agent_radius_m=0.2)
    assert g.is_free(7, 8) and not g.is_free(8, 8) and not g.is_free(12, 8) and g.is_free(13, 8)


def test_room_walls_respected():
    g = OccupancyGrid.from_footprints([Rect(0.0, 0.0, 3.0, 2.0)], [], agent_radius_m=0.2)
    assert g.shape == (13, 9) and (g.x0, g.y0) == (0.0, 0.0)
    assert not g.free[[0, 12], :].any() and not g.free[:, [0, 8]].any()
    assert g.free[1:12, 1:8].all()
    g = OccupancyGrid.from_footprints([Rect(0.0, 0.0, 3.0, 2.0)], [], agent_radius_m=0.3)
    assert not g.free[1, :].any() and g.free[2, 4]
    # bounds off the grid: points stay at multiples of the step
    g = OccupancyGrid.from_footprints([Rect(0.1, 0.1, 2.1, 2.1)], [])
    assert (g.x0, g.y0) == (0.25, 0.25) and g.shape == (8, 8)
    assert not g.is_free(0, 3) and g.is_free(1, 3)  # 0.15 m and 0.4 m from the wall


def two_rooms(openings=(), obstacles=()):
    rooms = [Rect(0.0, 0.0, 3.0, 3.0), Rect(3.0, 0.0, 6.0, 1.5)]  # an L: (4.5, 2.5) is outside both
    return OccupancyGrid.from_footprints(rooms, list(obstacles), agent_radius_m=0.2, openings=list(openings))


def test_door_opening_connects_rooms():
    a, b = (4, 4), (20, 3)  # (1.0, 1.0) in the west room, (5.0, 0.75) in the east room
    closed = two_rooms()
    assert closed.is_free(*a) and closed.is_free(*b) and not closed.free[12, :].any()  # wall at x = 3.0
    assert b not in closed.reachable(a)
    assert plan(closed, (*a, 0), [b]) is None and bfs_plan(closed, (*a, 0), [b]) is None
    door = Rect(2.8, 0.5, 3.2, 1.0)
    opened = two_rooms(openings=[door])
    assert [j for j in range(opened.shape[1]) if opened.free[12, j]] == [2, 3, 4]
    assert b in opened.reachable(a)
    p = plan(opened, (*a, 0), [b])
    assert p is not None and len(p) == len(bfs_plan(opened, (*a, 0), [b]))
    check_plan(opened, (*a, 0), p, [b])
    # an opening reaching outside every room frees nothing there
    outside = two_rooms(openings=[Rect(4.0, 2.0, 5.0, 3.0)])
    assert not outside.is_free(18, 10) and np.array_equal(outside.free, closed.free)
    # furniture standing in the doorway closes it again
    blocked = two_rooms(openings=[door], obstacles=[Rect(2.9, 0.0, 3.1, 3.0)])
    assert b not in blocked.reachable(a)


def test_blocked_cells_are_avoided():
    corridor = grid_from_ascii("..........")
    assert plan(corridor, (0, 0, 0), [(9, 0)], blocked=[(5, 0)]) is None
    assert bfs_plan(corridor, (0, 0, 0), [(9, 0)], blocked=[(5, 0)]) is None
    assert plan(corridor, (0, 0, 0), [(5, 0)], blocked=[(5, 0)]) is None  # a blocked goal is unreachable
    assert corridor.reachable((0, 0), blocked=[(5, 0)]) == {(i, 0) for i in range(5)}
    wide = grid_from_ascii("..........\n..........")
    blocked = [(3, 0), (6, 1)]
    p = plan(wide, (0, 0, 0), [(9, 0)], blocked=blocked)
    # 11 moves + 4 turns (leave row 0 before the block at i = 3, come back after the one at i = 6)
    assert len(p) == len(bfs_plan(wide, (0, 0, 0), [(9, 0)], blocked=blocked)) == 15
    check_plan(wide, (0, 0, 0), p, [(9, 0)], blocked)
    # the agent may always leave its own cell, even when it is blocked or not free
    assert plan(corridor, (2, 0, 0), [(4, 0)], blocked=[(2, 0)]) == ["MoveAhead", "MoveAhead"]
    assert len(plan(corridor, (2, 0, 0), [(2, 0)], blocked=[(2, 0)], goal_headings=180)) == 2
    assert plan(corridor, (2, 0, 0), [(2, 0)], blocked=[(2, 0)]) == []
    assert corridor.reachable((2, 0), blocked=[(2, 0), (4, 0)]) == {(0, 0), (1, 0), (2, 0), (3, 0)}
    walled = grid_from_ascii("#...")
    assert plan(walled, (0, 0, 0), [(3, 0)]) == ["MoveAhead"] * 3
    assert plan(walled, (1, 0, 180), [(0, 0)]) is None


def test_nearest_free():
    g = grid_from_ascii("""
#####
#...#
#####
""")
    assert g.nearest_free(*g.center(0, 0)) == (1, 1)
    assert g.nearest_free(*g.center(4, 2)) == (3, 1)
    assert g.nearest_free(*g.center(2, 1)) == (2, 1)
    assert g.nearest_free(*g.center(2, 1), blocked=[(2, 1)]) == (1, 1)  # tie (1, 1)/(3, 1): smallest (i, j)
    assert g.nearest_free(*g.center(2, 1), blocked=[(1, 1), (2, 1), (3, 1)]) is None
    rng = random.Random(5)
    for _ in range(100):
        g = random_grid(rng)
        x, y = rng.uniform(-1, 3), rng.uniform(-1, 3)
        blocked = [(rng.randrange(g.shape[0]), rng.randrange(g.shape[1])) for _ in range(2)]
        cands = [c for c in g.free_cells() if c not in blocked]
        got = g.nearest_free(x, y, blocked=blocked)
        if not cands:
            assert got is None
            continue
        best = min(np.hypot(*np.subtract(g.center(*c), (x, y))) for c in cands)
        assert np.isclose(np.hypot(*np.subtract(g.center(*got), (x, y))), best) and got in cands


def test_cells_and_execute():
    g = OccupancyGrid.from_footprints([Rect(-1.0, 0.5, 2.0, 3.0)], [])
    assert (g.x0, g.y0) == (-1.0, 0.5)
    assert g.cell_of(-1.0, 0.5) == (0, 0) and g.cell_of(-0.88, 0.62) == (0, 0)
    assert g.cell_of(-0.87, 0.63) == (1, 1) and g.cell_of(-0.875, 0.625) == (1, 1)  # halves round up
    for c in [(0, 0), (3, 7), (12, 10)]:
        assert g.cell_of(*g.center(*c)) == c
    assert not g.in_bounds(13, 0) and not g.in_bounds(-1, 0) and not g.is_free(-1, 0)
    assert execute((0, 0, 0), ["RotateLeft", "MoveAhead"]) == (0, 1, 90)
    assert execute((0, 0, 90), ["RotateLeft", "MoveAhead", "RotateLeft", "MoveAhead"]) == (-1, -1, 270)
    assert execute((2, 2, 360), ["RotateRight", "MoveAhead"]) == (2, 1, 270)
    assert execute((2, 2, -90), ["RotateLeft"] * 4) == (2, 2, 270)


def test_bad_input_raises_clear_errors():
    g = OccupancyGrid(np.ones((4, 3), bool))
    with pytest.raises(ValueError, match=r"start cell \(4, 0\) is outside the grid"):
        plan(g, (4, 0, 0), [(1, 1)])
    with pytest.raises(ValueError, match="outside the grid"):
        bfs_plan(g, (0, -1, 0), [(1, 1)])
    with pytest.raises(ValueError, match="outside the grid"):
        g.reachable((9, 9))
    with pytest.raises(ValueError, match="multiple of 90"):
        plan(g, (0, 0, 45), [(1, 1)])
    with pytest.raises(ValueError, match="multiple of 90"):
        plan(g, (0, 0, 0), [(1, 1)], goal_headings=100)
    with pytest.raises(ValueError, match="two integers"):
        plan(g, (0, 0, 0), [(0.5, 1.25)])  # world coordinates instead of cells
    with pytest.raises(ValueError, match="goal must be a cell"):
        plan(g, (0, 0, 0), (1, 1))  # one cell instead of an iterable of cells
    with pytest.raises(ValueError, match=r"start must be \(i, j, heading_deg\)"):
        plan(g, (0, 0), [(1, 1)])
    with pytest.raises(ValueError, match="unknown action"):
        execute((0, 0, 0), ["MoveBack"])
    with pytest.raises(ValueError, match="single string"):
        execute((0, 0, 0), "MoveAhead")
    with pytest.raises(ValueError, match="finite"):
        g.nearest_free(float("nan"), 0.0)
    with pytest.raises(ValueError, match="at least one room"):
        OccupancyGrid.from_footprints([], [])
    with pytest.raises(ValueError, match="xmin <= xmax"):
        Rect(1.0, 0.0, 0.0, 1.0)
    # goals that cannot be reached are not errors
    assert plan(g, (0, 0, 0), [(10, 10)]) is None and plan(g, (0, 0, 0), []) is None
