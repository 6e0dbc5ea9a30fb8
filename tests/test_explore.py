"""Tests for hitmem_cli.explore: the ego map from depth, frontiers, and frontier pre-exploration on real scenes.

Ground truth (the simulator's reachable grid, furniture footprints) is read here only to judge the explorer.
"""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from hitmem_cli.explore import (
    FREE,
    UNKNOWN,
    EgoMap,
    ExplorationResult,
    FrontierExplorer,
    coverage,
    frontiers,
)
from hitmem_cli.explore.frontier import _rotation_plan
from hitmem_cli.perception.types import Frame

DATA = Path(__file__).parent / "data"
EXPLORE = Path(__file__).resolve().parents[1] / "hitmem_cli" / "explore"


# ---- synthetic frames: exact geometry, no simulator --------------------------------------------------------------


def synthetic_frame(cam=(0.0, 0.0, 1.5), heading_deg=0.0, pitch_deg=30.0, walls=(), size=400, fov_deg=90.0):
    """A depth frame of a floor (z = 0) and walls ``(x, height)``: planes x = const facing the camera, up to
    height; camera-to-world rotation built from heading (ccw from +x) and pitch (+ looks down)."""
    f = size / 2 / math.tan(math.radians(fov_deg) / 2)
    K = np.array([[f, 0, size / 2], [0, f, size / 2], [0, 0, 1.0]])
    th, p = math.radians(heading_deg), math.radians(pitch_deg)
    fwd = np.array([math.cos(p) * math.cos(th), math.cos(p) * math.sin(th), -math.sin(p)])
    right = np.array([math.sin(th), -math.cos(th), 0.0])
    up = np.cross(right, fwd)
    R = np.column_stack([right, up, -fwd])
    v, u = np.mgrid[0:size, 0:size]
    dcam = np.stack([(u + 0.5 - size / 2) / f, -(v + 0.5 - size / 2) / f, -np.ones(u.shape)], -1)
    dw = dcam @ R.T
    c = np.asarray(cam, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(dw[..., 2] < 0, -c[2] / dw[..., 2], np.inf)
        for wx, height in walls:
            tw = np.where(dw[..., 0] > 0, (wx - c[0]) / dw[..., 0], np.inf)
            zw = c[2] + dw[..., 2] * tw
            t = np.where((tw < t) & (zw >= 0) & (zw <= height), tw, t)
    depth = np.where(np.isfinite(t), t, 0.0).astype(np.float32)
    return Frame(None, depth, np.full(depth.shape, -1, np.int32), (), K, c, R, 0)


def test_ego_map_floor_wall_and_unknown():
    m = EgoMap()
    m.update(synthetic_frame(walls=[(3.0, 2.5)]))
    assert m.state_at(2.0, 0.0) == FREE  # floor in view
    assert m.state_at(2.0, 1.0) == FREE
    assert m.occupied_fraction(2.97, -1.5, 3.03, 1.5) > 0.8  # the wall (a line of cells at x = 3)
    assert m.occupied_fraction(0.5, -1.0, 2.8, 1.0) == 0.0
    assert m.state_at(3.5, 0.0) == UNKNOWN  # behind the wall
    assert m.state_at(-1.0, 0.0) == UNKNOWN  # behind the camera
    assert m.state_at(2.0, 3.0) == UNKNOWN  # outside the 90 degree field of view
    assert m.x0 % 0.25 == pytest.approx(0.0) and m.y0 % 0.25 == pytest.approx(0.0)
    assert 9.0 < m.free_area_m2() < 14.0  # the floor trapezoid in view up to the wall: about 11.6 m2
    assert len(m.camera_positions) == 1 and m.frames == 1
    grid = m.nav_grid()
    assert grid.step_m == 0.25
    assert grid.is_free(*grid.cell_of(2.0, 0.0))
    assert not grid.is_free(*grid.cell_of(3.0, 0.0))  # the wall
    assert grid.is_free(*grid.cell_of(2.75, 0.0))  # 0.25 m from the wall: the agent's disc is clear, as in sim/
    assert not grid.is_free(*grid.cell_of(0.25, 0.0))  # its disc reaches the unseen floor at the camera's feet
    assert not grid.is_free(*grid.cell_of(-1.0, 0.0))  # unknown counts as blocked
    fr = frontiers(m, 1)
    assert fr and all(f.size >= 1 for f in fr)
    assert sum(f.size for f in fr) == sum(len(f.cells) for f in fr)
    assert [f.size for f in fr] == sorted((f.size for f in fr), reverse=True)


def test_ego_map_grows_and_accumulates():
    m = EgoMap()
    m.update(synthetic_frame(walls=[(3.0, 2.5)]))
    shape = m.shape
    m.update(synthetic_frame(cam=(0.0, 0.0, 1.5), heading_deg=180.0, walls=()))
    assert m.shape[0] > shape[0]  # grew west
    assert m.state_at(2.0, 0.0) == FREE and m.occupied_fraction(2.97, -1.0, 3.03, 1.0) > 0.8  # kept
    assert m.state_at(-2.0, 0.0) == FREE
    assert m.x0 % 0.25 == pytest.approx(0.0)


def test_shadow_behind_a_low_obstacle_stays_unknown():
    """Rays passing above a 0.6 m wall do not clear the floor in its shadow (by default); the crude full-ray
    approximation does."""
    frame = synthetic_frame(walls=[(2.0, 0.6), (5.0, 2.5)])
    strict, crude = EgoMap(), EgoMap(ray_free_below_m=float("inf"))
    strict.update(frame)
    crude.update(frame)
    for m in (strict, crude):
        assert m.occupied_fraction(1.97, -1.0, 2.03, 1.0) > 0.8
        assert m.state_at(1.5, 0.0) == FREE
        assert m.state_at(4.0, 0.0) == FREE  # floor seen again past the shadow (ends near x = 3.33)
    assert strict.state_at(2.4, 0.0) == UNKNOWN
    assert crude.state_at(2.4, 0.0) == FREE


def test_walls_between_tells_a_room_wall_from_furniture():
    """A 2.5 m wall reaches the wall band, a 1.6 m shelf does not: a pose behind the wall has the wall between it
    and a box against it; a pose on the box's own side, or looking past the shelf, has none; the part of the line
    inside the box itself never counts (its back touches the wall)."""
    m = EgoMap()
    m.update(synthetic_frame(walls=[(2.0, 1.6), (3.0, 2.5)], pitch_deg=0.0))
    m.update(synthetic_frame(cam=(1.0, 0.0, 1.5), walls=[(3.0, 2.5)], pitch_deg=0.0))
    target, lo, hi = np.array([2.8, 0.0]), np.array([2.6, -0.3, 0.0]), np.array([3.0, 0.3, 0.9])
    behind = np.array([[3.6, 0.0], [3.4, 0.5]])
    in_front = np.array([[1.5, 0.0], [2.3, -0.6], [0.5, 0.2]])  # the last one past the shelf at x = 2
    assert m.walls_between(behind, target, lo, hi).all()
    assert not m.walls_between(in_front, target, lo, hi).any()
    assert m.walls_between(behind, target, lo - 0.0, np.array([3.8, 0.6, 0.9])).tolist() == [False, False]
    unseen = EgoMap()
    assert unseen.walls_between(behind, target, lo, hi).tolist() == [False, False]  # no frame, no wall
    with pytest.raises(ValueError, match="wall_band_m"):
        EgoMap(wall_band_m=(2.0, 1.9))


def test_ego_map_checks_its_options():
    with pytest.raises(ValueError, match="cell_m"):
        EgoMap(cell_m=0.07)
    with pytest.raises(ValueError, match="stride"):
        EgoMap(stride=0)
    with pytest.raises(ValueError, match="band"):
        EgoMap(obstacle_band_m=(0.01, 1.8))
    with pytest.raises(ValueError, match="navigable"):
        coverage(EgoMap(), [])
    assert frontiers(EgoMap()) == []
    assert EgoMap().state_at(0.0, 0.0) == UNKNOWN


def test_rotation_plan_is_shortest():
    assert _rotation_plan(0, set()) == []
    assert _rotation_plan(0, {1}) == ["RotateLeft"]
    assert _rotation_plan(0, {3}) == ["RotateRight"]
    assert _rotation_plan(0, {1, 2, 3}) == ["RotateLeft"] * 3
    assert _rotation_plan(2, {1, 3}) in (["RotateLeft", "RotateRight", "RotateRight"], ["RotateLeft"] * 3)
    assert len(_rotation_plan(0, {1, 3})) == 3


# ---- exploration on real scenes ------------------------------------------------------------------------------------


def _explore(scene: str, **kw):
    from hitmem_cli.sim.env import DynaEnv

    env = DynaEnv(scene, render_rgb=False)
    try:
        env.reset(options=kw.pop("options", None))
        seen = []
        t0 = env.log.ego_steps
        res = FrontierExplorer(**kw).run(env, on_frame=seen.append)
        grid = env.scene.grid
        reach = [grid.center(*c) for c in sorted(grid.reachable(env.world.agents["ego"].cell))]
        final = env.world.agents["ego"]
        boxes = {f.id: env.rules.object_aabb(f.id) for f in env.scene.spec.furniture}
        return res, {"seen": seen, "steps": env.log.ego_steps - t0, "reach": reach, "boxes": boxes,
                     "final": (*grid.center(*final.cell), final.heading, final.horizon)}
    finally:
        env.close()


SCENES = {"tiny": str(DATA / "tiny_room.yaml"), "kitchen_1": "kitchen_1"}


@pytest.fixture(scope="module", params=sorted(SCENES))
def explored(request):
    return request.param, _explore(SCENES[request.param])


def test_exploration_returns_to_the_spawn_and_counts_steps(explored):
    name, (res, gt) = explored
    assert isinstance(res, ExplorationResult)
    assert res.returned
    assert gt["final"][:3] == pytest.approx(res.start_pose[:3]) and gt["final"][3] == pytest.approx(0.0)
    assert res.steps == gt["steps"] == res.explore_steps + res.return_steps
    assert 0 < res.explore_steps <= 200
    assert res.stop_reason == "no frontier"
    assert len(gt["seen"]) == res.frames == len(res.poses)  # on_frame saw every observation
    assert res.frames == res.steps + 1  # the start frame, then one per ego step
    assert res.path[0] == res.path[-1] == res.start_pose[:2]
    hops = [abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in zip(res.path, res.path[1:], strict=False)]
    assert hops == pytest.approx([0.25] * len(hops))  # one MoveAhead at a time


def test_exploration_covers_the_reachable_floor(explored):
    name, (res, gt) = explored
    cov = res.coverage(gt["reach"])
    assert cov >= 0.8, f"{name}: coverage {cov:.3f}"
    assert res.nav_coverage(gt["reach"]) >= 0.75
    assert coverage(res.ego_map, gt["reach"]) == cov
    assert res.free_area_m2 > 0.7 * len(gt["reach"]) * 0.25 ** 2


def test_furniture_footprints_are_occupied(explored):
    name, (res, gt) = explored
    lo, hi = gt["boxes"]["table_1" if name == "tiny" else "diningtable_1"]
    rect = (lo[0], lo[1], hi[0], hi[1])
    if name == "tiny":
        assert rect == pytest.approx((1.3, 1.05, 2.7, 1.95), abs=0.03)  # 1.4 x 0.9 m around (2.0, 1.5)
    frac = res.ego_map.occupied_fraction(*rect)
    assert frac >= 0.8, f"{name}: table footprint {frac:.2f} occupied"
    if name == "tiny":  # and the open floor around it is free
        x0, y0, x1, y1 = rect
        for strip in ((x0, y0 - 0.45, x1, y0 - 0.3), (x0, y1 + 0.3, x1, y1 + 0.45), (x0 - 0.45, y0, x0 - 0.3, y1)):
            assert res.ego_map.occupied_fraction(*strip) == 0.0
            assert res.ego_map.is_free((strip[0] + strip[2]) / 2, (strip[1] + strip[3]) / 2)


def test_exploration_is_deterministic(explored):
    name, (res, _) = explored
    again, _ = _explore(SCENES[name])
    assert again.path == res.path and again.poses == res.poses and again.steps == res.steps
    assert again.targets == res.targets
    assert np.array_equal(again.ego_map.state, res.ego_map.state)


def test_exploration_from_another_start_pose_returns_there():
    res, gt = _explore(SCENES["tiny"], options={"ego_pose": (3.5, 2.25, 180)})
    assert res.start_pose[:3] == (3.5, 2.25, 180) and res.returned
    assert gt["final"][:3] == pytest.approx((3.5, 2.25, 180))
    assert res.coverage(gt["reach"]) >= 0.8


def test_step_budget_is_respected():
    res, gt = _explore(SCENES["kitchen_1"], max_steps=8)
    assert res.stop_reason == "budget"
    assert res.explore_steps <= 8
    assert res.returned and res.steps == gt["steps"]
    res, gt = _explore(SCENES["tiny"], max_steps=0)
    assert res.steps == 0 and res.returned and res.frames == 1


# ---- the honesty boundary ------------------------------------------------------------------------------------------

ALLOWED_SIM = {"hitmem_cli.sim.navigation", "hitmem_cli.sim.actions"}


def _imports(path: Path) -> set[str]:
    """Absolute module names a file imports (relative imports resolved against hitmem_cli.explore)."""
    package = ["hitmem_cli", "explore"]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            mod = ".".join([*base, *(node.module.split(".") if node.module else [])])
            out.add(mod)
            out.update(f"{mod}.{a.name}" for a in node.names)  # `from ..sim import world` names a module
    return out


def test_explore_imports_no_simulator_internals():
    files = sorted(EXPLORE.glob("*.py"))
    assert {f.name for f in files} >= {"__init__.py", "frontier.py"}
    for f in files:
        for mod in _imports(f):
            if mod == "hitmem_cli.sim" or mod.startswith("hitmem_cli.sim."):
                assert any(mod == a or mod.startswith(a + ".") for a in ALLOWED_SIM), f"{f.name} imports {mod}"
    assert "hitmem_cli.sim.navigation" in _imports(EXPLORE / "frontier.py")


def test_import_checker_sees_relative_imports(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from ..sim import world\nfrom ..sim.scene import load_scene\nimport hitmem_cli.sim.env\n")
    mods = _imports(bad)
    assert {"hitmem_cli.sim.world", "hitmem_cli.sim.scene", "hitmem_cli.sim.env"} <= mods
