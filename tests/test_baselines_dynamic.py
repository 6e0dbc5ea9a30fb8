"""The DynaMem and DovSG baselines on synthetic percepts (64 x 64 depth images, hand-made detections, real MiniLM).

Camera conventions as perception's: camera-to-world rotation, the camera looks along its -z, y up; pixel (u, v) at
z-depth d back-projects to cam_pos + cam_rot @ [(u + 0.5 - cx) d / fx, -(v + 0.5 - cy) d / fy, -d].
"""

from __future__ import annotations

import math
import os
import platform
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from test_retrieval import _imported_modules, _is_sim

from hitmem_cli.errors import HitmemError
from hitmem_cli.methods.dovsg import DovSG
from hitmem_cli.methods.dynamem import DynaMem
from hitmem_cli.perception.embeddings import get_encoder, label_text
from hitmem_cli.perception.types import Detection, Percept

ROOT = Path(__file__).resolve().parents[1]
H = W = 64
K = np.array([[32.0, 0.0, 32.0], [0.0, 32.0, 32.0], [0.0, 0.0, 1.0]])  # 90 deg field of view
CAM = np.array([0.0, 0.0, 1.5])
FORWARD = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])  # looks along world +x
DOWN = np.eye(3)  # looks along world -z


@pytest.fixture(scope="module")
def enc():
    return get_encoder()


def emb(enc, label: str) -> np.ndarray:
    return np.asarray(enc.encode([label_text(label)])[0], np.float32)


def face_points(x: float, y0: float, y1: float, z0: float, z1: float, step: float = 0.025) -> np.ndarray:
    """A grid of points on the plane x = const (a face seen by the FORWARD camera)."""
    ys = np.arange(y0 + step / 2, y1, step)
    zs = np.arange(z0 + step / 2, z1, step)
    yy, zz = np.meshgrid(ys, zs, indexing="ij")
    return np.stack([np.full(yy.size, x), yy.ravel(), zz.ravel()], axis=1)


def box_points(lo, hi, step: float = 0.025) -> np.ndarray:
    """A filled grid of points in the box lo..hi (a detection's voxel-downsampled cloud)."""
    axes = [np.arange(a + step / 2, b, step) for a, b in zip(lo, hi, strict=True)]
    g = np.meshgrid(*axes, indexing="ij")
    return np.stack([a.ravel() for a in g], axis=1)


def det(enc, label: str, points: np.ndarray, tick: int = 0) -> Detection:
    p = np.asarray(points, np.float64)
    c = p.mean(axis=0)
    return Detection(label=label, score=1.0, mask=None, bbox=(0, 0, 8, 8), points=p, centroid=c,
                     embedding=emb(enc, label), pixels=400, distance_m=float(np.linalg.norm(c - CAM)), tick=tick)


def forward_depth(wall_x: float = 3.0, box=None, occluder_x: float | None = None) -> np.ndarray:
    """z-depth of the FORWARD camera at CAM: a wall at x = wall_x, optionally a box face (x, y0, y1, z0, z1) and a
    full-image occluder at x = occluder_x."""
    u, v = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)
    depth = np.full((H, W), wall_x - CAM[0])
    if box is not None:
        x, y0, y1, z0, z1 = box
        d = x - CAM[0]
        y = CAM[1] - (u - K[0, 2]) * d / K[0, 0]
        z = CAM[2] - (v - K[1, 2]) * d / K[1, 1]
        depth = np.where((y >= y0) & (y <= y1) & (z >= z0) & (z <= z1), d, depth)
    if occluder_x is not None:
        depth = np.full((H, W), occluder_x - CAM[0])
    return depth.astype(np.float32)


def percept(tick: int, detections=(), depth=None, rot=FORWARD, cam=CAM) -> Percept:
    return Percept(tick=tick, cam_pos=np.asarray(cam, float), cam_rot=rot, detections=tuple(detections), agents=(),
                   depth=depth, intrinsics=K if depth is not None else None)


APPLE_BOX = (1.5, -0.1, 0.1, 1.4, 1.6)  # a face 1.5 m in front of the camera, at eye height


def apple_face(enc, tick: int = 1) -> Detection:
    x, y0, y1, z0, z1 = APPLE_BOX
    return det(enc, "Apple", face_points(x + 0.0125, y0, y1, z0, z1), tick)


# ------------------------------------------------------------------------------------------------ DynaMem


def test_dynamem_removes_a_ghost_seen_empty_and_keeps_the_occluded(enc):
    def with_apple():
        m = DynaMem(enc)
        m.observe(percept(1, [apple_face(enc)], forward_depth(box=APPLE_BOX)), "explore")
        assert m.stats()["memory_voxels"] > 0
        return m

    m = with_apple()
    c = m.search("Apple").next()
    assert c.kind == "object" and c.stage == "semantic" and c.sim == pytest.approx(1.0, abs=1e-3)
    assert np.all(c.bbox_min <= [1.5, 0.0, 1.5]) and np.all(c.bbox_max >= [1.5, 0.0, 1.5])
    # re-observed (its detection there): kept
    m.observe(percept(2, [apple_face(enc, 2)], forward_depth(box=APPLE_BOX)), "execute")
    n = m.stats()["memory_voxels"]
    assert n > 0 and m.stats()["removed_voxels"] == 0
    # the place seen empty (the wall behind shows through, nothing detected there): every voxel goes
    m.observe(percept(3, [], forward_depth()), "execute")
    assert m.stats()["memory_voxels"] == 0 and m.stats()["removed_voxels"] == n
    c = m.search("Apple").next()
    assert c is None or c.kind == "place"  # no memory candidate any more
    # the same view, but something nearer than the apple by more than 0.1 m hides it: kept
    m = with_apple()
    n = m.stats()["memory_voxels"]
    m.observe(percept(3, [], forward_depth(occluder_x=1.2)), "execute")
    assert m.stats()["memory_voxels"] == n
    # a detection of another kind on that spot does not keep it: the feature must be similar
    m.observe(percept(4, [det(enc, "Laptop", face_points(1.5125, -0.1, 0.1, 1.4, 1.6))],
                      forward_depth(box=APPLE_BOX)), "execute")
    assert m.search("Apple").next() is None or m.search("Apple").next().kind == "place"
    # beyond 2.5 m nothing is removed (and nothing is added)
    m = DynaMem(enc)
    m.observe(percept(1, [det(enc, "Apple", face_points(3.2, -0.1, 0.1, 1.4, 1.6))], forward_depth(4.0)), "explore")
    assert m.stats()["memory_voxels"] == 0


def test_dynamem_query_returns_the_best_similarity_object_above_threshold(enc):
    m = DynaMem(enc)
    cup = det(enc, "Cup", box_points([1.0, 0.5, 0.8], [1.1, 0.6, 0.9]))
    mug = det(enc, "Mug", box_points([1.0, -0.6, 0.8], [1.1, -0.5, 0.9]))
    m.observe(percept(1, [cup, mug]), "explore")  # no depth: nothing can be removed
    c = m.search("Mug").next()
    assert c.kind == "object" and c.label == "Mug" and c.sim == pytest.approx(1.0, abs=1e-3)
    assert c.position[1] < 0 and np.all(c.bbox_min <= c.position) and np.all(c.position <= c.bbox_max)
    assert np.allclose(c.bbox_min, [1.0, -0.6, 0.8], atol=0.06) and np.allclose(c.bbox_max, [1.1, -0.5, 0.9], atol=0.06)
    # a look-alike passes the MiniLM threshold (0.81 > 0.7); an unrelated category does not
    assert m.search("Cup").next().position[1] > 0
    s = m.search("Laptop")
    c = s.next()
    assert c is None or c.kind == "place"
    # after a failed look at the best cluster, the next one
    s = m.search("Mug")
    first = s.next()
    s.report(first, False)
    second = s.next()
    assert second.kind == "object" and second.position[1] > 0 and 0.7 < second.sim < 0.9  # the cup
    s.report(second, True)
    rec = s.record()
    assert rec["found"] and [a["found"] for a in rec["attempts"]] == [False, True]
    assert not rec["relocation_started"] and not rec["relocation_found"]
    # furniture uses the stricter floor: a side table is not "a dining table"
    m.observe(percept(2, [det(enc, "SideTable", box_points([2.0, -0.3, 0.0], [2.4, 0.1, 0.6], 0.05))]), "execute")
    c = m.search("DiningTable", kind="carrier").next()
    assert c is None or c.kind == "place"
    assert m.search("SideTable", kind="carrier").next().kind == "carrier"


def _floor_scene(enc, params=None):
    """A camera 1.5 m above the floor looking down sees x, y in [-1.5, 1.5]: the floor, except for pixels right of
    u = 52, which see a block top 0.5 m high (x in [0.625, 1.0]), at tick 5; then the clock moves on to tick 30
    (a frame without depth). Every depth pixel is used: at 64 x 64 the default stride of 8 leaves 0.375 m gaps."""
    m = DynaMem(enc, {"depth_stride": 1, **(params or {})})
    u = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)[0]
    depth = np.where(u - K[0, 2] >= 20, 1.0, 1.5).astype(np.float32)
    m.observe(percept(5, [], depth, rot=DOWN), "explore")
    m.observe(percept(30, [], None, rot=DOWN), "execute")
    return m


def test_dynamem_lost_object_search_scores_edge_cells_by_recency(enc):
    m = _floor_scene(enc)
    mp = m.exploration_map()
    assert mp["reachable"].sum() > 500 and mp["obstacle"].sum() > 50
    places = m.exploration_places()
    assert places and len(places) == int(mp["edge"].sum())
    seen = 1.0 / (1.0 + math.exp(-0.1 * ((30 - 5) - 10)))  # sigmoid(0.1 (25 - 10)) = 0.818
    scores = [p["score"] for p in places]
    assert set(scores) == {1.0, math.ceil(seen * 100) / 100}  # never seen: 1; seen at tick 5: rounded up
    assert all(p["history"] == -1 for p in places if p["score"] == 1.0)
    assert all(p["history"] == 5 for p in places if p["score"] < 1.0)
    # best first: score, then distance to the ego, then coordinates
    keys = [(-p["score"], p["distance_m"], p["cell"]) for p in places]
    assert keys == sorted(keys)
    assert places[0]["score"] == 1.0 and places[0]["xy"][0] < -1.5  # never seen, nearest; ties: lowest cell
    assert all(p["xy"][0] > 0.25 for p in places if p["score"] < 1.0)  # the block and 3 cells around it
    assert any(abs(p["xy"][0] - 0.65) < 1e-6 and abs(p["xy"][1]) < 1.4 for p in places)  # the block's edge
    # deterministic
    assert [p["cell"] for p in _floor_scene(enc).exploration_places()] == [p["cell"] for p in places]
    # the search: nothing in memory -> "place" candidates (stage explore), each failure moves on
    s = m.search("Apple")
    c1 = s.next()
    assert c1.kind == "place" and c1.stage == "explore" and c1.score == 1.0
    assert np.allclose(c1.position, [*places[0]["xy"], 0.5]) and np.allclose(c1.bbox_max - c1.bbox_min, 0.5)
    assert s.next().node_id == c1.node_id  # the same answer until something is reported
    s.report(c1, False)
    c2 = s.next()
    assert c2.kind == "place" and np.linalg.norm(c2.position[:2] - c1.position[:2]) > 0.5
    s.report(c2, True)
    rec = s.record()
    assert rec["relocation_started"] and rec["relocation_found"] and rec["relocation_trigger"] == "no_candidate"
    # stretch_ai robot_agent_dynamem.py: a look-around before each query, at most navigate(max_step=10) queries
    assert s.look_around and not _floor_scene(enc, {"look_around": False}).search("Apple").look_around
    s = _floor_scene(enc, {"max_queries": 3}).search("Apple")
    for _ in range(3):
        s.report(s.next(), False)
    assert s.next() is None and len(s.record()["attempts"]) == 3
    # bounded: at most max_explore places per search
    s = _floor_scene(enc, {"max_explore": 2}).search("Apple")
    for _ in range(2):
        s.report(s.next(), False)
    assert s.next() is None


# ------------------------------------------------------------------------------------------------ DovSG


def _dovsg_with_apple(enc, views: int = 3, params: dict | None = None) -> DovSG:
    m = DovSG(enc, params)
    for t in range(1, views + 1):
        m.observe(percept(t, [apple_face(enc, t)], forward_depth(box=APPLE_BOX)), "explore")
    return m


def test_dovsg_updates_only_after_manipulation(enc):
    m = _dovsg_with_apple(enc)
    assert m.search("Apple").next() is not None  # three detections: the object counts
    before = m.stats()
    m.observe(percept(4, [], forward_depth()), "execute")  # the place seen empty, no manipulation: ignored
    assert m.stats()["memory_voxels"] == before["memory_voxels"] and m.stats()["frames_ignored"] == 1
    assert m.search("Apple").next() is not None
    m.observe(percept(5, [], forward_depth(occluder_x=1.2)), "manipulate")  # hidden: nothing seen through
    assert m.stats()["memory_voxels"] == before["memory_voxels"]
    m.observe(percept(6, [], forward_depth()), "manipulate")  # seen empty right after a manipulation
    st = m.stats()
    assert st["objects_deleted"] == 1 and st["memory_objects"] == 0 and m.search("Apple").next() is None
    # the update window: the frames after a manipulation update too, then the map is frozen again
    m = _dovsg_with_apple(enc)
    m.observe(percept(4, [], forward_depth(occluder_x=1.2)), "manipulate")
    m.observe(percept(5, [], forward_depth()), "execute")  # 1st frame of the window: updates
    assert m.stats()["objects_deleted"] == 1
    m = _dovsg_with_apple(enc)
    m.observe(percept(4, [], forward_depth(occluder_x=1.2)), "manipulate")
    for t in range(5, 10):
        m.observe(percept(t, [], forward_depth(occluder_x=1.2)), "execute")  # the 5 window frames
    m.observe(percept(10, [], forward_depth()), "execute")  # the window is closed
    assert m.stats()["objects_deleted"] == 0 and m.search("Apple").next() is not None
    # a new object seen in an update window counts after 2 detections (3 in the exploration)
    m = DovSG(enc)
    for t in (1, 2):
        m.observe(percept(t, [apple_face(enc, t)], forward_depth(box=APPLE_BOX)), "explore")
    assert m.search("Apple").next() is None  # two detections in the exploration: dropped
    mug = det(enc, "Mug", box_points([1.0, 0.4, 1.0], [1.1, 0.5, 1.1]))
    mug_depth = forward_depth(box=(1.0, 0.4, 0.5, 1.0, 1.1))
    m.observe(percept(3, [mug], mug_depth), "manipulate")
    assert m.search("Mug").next() is None
    m.observe(percept(4, [mug], mug_depth), "execute")
    assert m.search("Mug").next() is not None


def test_dovsg_refreshes_its_map_with_the_views_where_it_arrives_to_act(enc):
    """BJHYZJ/DovSG controller.py run_tasks: the views after "Go to" ground the next action. The frames before a
    visit is reported update the map: the ghost there is deleted, a moved object seen there enters it."""
    m = _dovsg_with_apple(enc)
    s = m.search("Apple")
    ghost = s.next()
    mug = det(enc, "Mug", box_points([1.0, 0.4, 1.0], [1.1, 0.5, 1.1]))
    for t in range(4, 12):  # the walk, then the place seen empty with a mug beside it: not used while walking
        m.observe(percept(t, [mug], forward_depth(box=(1.0, 0.4, 0.5, 1.0, 1.1))), "execute")
    assert m.stats()["objects_deleted"] == 0 and m.search("Mug").next() is None
    s.report(ghost, False)  # the visit ends: the last arrival_frames frames update the map
    st = m.stats()
    assert st["frames_arrival"] == 5 and st["frames_ignored"] == 3 and st["updates"] == 1
    assert st["objects_deleted"] == 1 and s.next() is None  # the ghost is gone, nothing else is an apple
    assert m.search("Mug").next() is not None  # the mug seen there counts (2+ detections in an update)
    off = _dovsg_with_apple(enc, params={"arrival_frames": 0})
    off_search = off.search("Apple")
    off.observe(percept(4, [], forward_depth()), "execute")
    off_search.report(off_search.next(), False)
    assert off.stats()["objects_deleted"] == 0  # arrival_frames=0: only manipulation updates, as before


def test_dovsg_association_merges_views_and_separates_others(enc):
    m = DovSG(enc)
    a = box_points([1.0, 0.0, 0.7], [1.2, 0.2, 0.9])
    b = a + np.array([0.05, 0.0, 0.0])  # the same object, 5 cm off: 3/4 of its voxels shared
    m.observe(percept(1, [det(enc, "Apple", a)]), "explore")
    m.observe(percept(2, [det(enc, "Apple", b)]), "explore")
    assert len(m.objects) == 1
    (obj,) = m.objects.values()
    assert obj.n_det == 2 and len(obj.keys) == len(np.unique(np.concatenate([a, b]).round(4), axis=0))
    # score = 0.5 * 0.75 + 0.4 * 1 + 0.1 * 1 = 0.875 >= 0.75; 4 voxels further: again 6 of 8 layers shared
    m.observe(percept(3, [det(enc, "Apple", a + np.array([0.1, 0.0, 0.0]))]), "explore")
    assert len(m.objects) == 1
    # a different object on the same spot (0.5 + 0.5 * cos 0.41 < 0.75), the same label far away: new objects
    m.observe(percept(4, [det(enc, "Television", a)]), "explore")
    m.observe(percept(5, [det(enc, "Apple", a + np.array([0.0, 2.0, 0.0]))]), "explore")
    assert sorted(o.label for o in m.objects.values()) == ["Apple", "Apple", "Television"]
    # 3 of 8 layers shared: 0.5 * 0.375 + 0.5 < 0.75: a new object
    m.observe(percept(6, [det(enc, "Apple", a + np.array([0.0, 0.0, 0.1333]))]), "explore")
    assert len(m.objects) == 4
    # the end of the exploration: objects seen fewer than 3 times are dropped
    m.finish_exploration()
    assert [o.label for o in m.counted()] == ["Apple"] and m.counted()[0].n_det == 3


def _dovsg_scene(enc) -> DovSG:
    """A dining table (top at 0.75 m) with an apple on it, a second apple on the floor far away (seen first), a
    box with a pen inside it; every detection seen three times."""
    m = DovSG(enc)
    table = np.concatenate([box_points([1.0, 1.0, 0.70], [2.0, 1.8, 0.75]),
                            box_points([1.0, 1.0, 0.0], [1.05, 1.05, 0.70])])
    dets = [det(enc, "Apple", box_points([4.0, -2.0, 0.0], [4.1, -1.9, 0.1])),
            det(enc, "DiningTable", table),
            det(enc, "Apple", box_points([1.5, 1.4, 0.75], [1.6, 1.5, 0.85])),
            det(enc, "Box", np.concatenate([box_points([3.0, 0.0, 0.3], [3.4, 0.4, 0.325]),
                                            box_points([3.0, 0.0, 0.3], [3.025, 0.4, 0.6])])),
            det(enc, "Pen", box_points([3.1, 0.1, 0.35], [3.3, 0.15, 0.4]))]
    for t in (1, 2, 3):
        m.observe(percept(t, dets), "explore")
    return m


def test_dovsg_a_on_b_query_and_no_lost_object_search(enc):
    m = _dovsg_scene(enc)
    first = m.search("Apple").next()
    assert first.kind == "object" and first.position[0] > 3.5  # plain "A": the best A (ties: the oldest)
    s = m.search("Apple", source="DiningTable")
    c = s.next()
    assert c.label == "Apple" and c.position[0] < 2.0 and c.position[2] > 0.75  # the A nearest a B
    s.report(c, False)
    c2 = s.next()
    assert c2.position[0] > 3.5  # then the rest of the (stale) map
    s.report(c2, False)
    assert s.next() is None  # no search for lost objects
    rec = s.record()
    assert not rec["found"] and len(rec["attempts"]) == 2
    assert not rec["relocation_started"] and not rec["relocation_found"]
    # furniture lookups: the carrier floor, each once
    t = m.search("DiningTable", kind="carrier")
    c = t.next()
    assert c.kind == "carrier" and c.label == "DiningTable"
    t.report(c, False)
    assert t.next() is None
    assert m.search("SideTable", kind="carrier").next() is None
    # the scene graph: floor, "on", "in"
    objs = {o.id: o for o in m.counted()}

    def name(o):
        return o.label + ("@floor" if o.label == "Apple" and o.centres[:, 2].min() < 0.15 else "")

    rel = {name(objs[i]): (r, name(objs[p]) if p else "floor") for i, (r, p) in m.scene_graph().items()}
    assert rel == {"DiningTable": ("on", "floor"), "Apple@floor": ("on", "floor"), "Apple": ("on", "DiningTable"),
                   "Box": ("on", "floor"), "Pen": ("in", "Box")}
    st = m.stats()
    assert st["graph_in"] == 1 and st["graph_on"] == 1 and st["graph_floor"] == 3


_KERNEL_SCRIPT = """
import hashlib, numpy as np
from hitmem_cli.methods import dynamem
from hitmem_cli.perception.types import Percept
rng = np.random.default_rng(7)
P = rng.normal(0, 3, (20000, 3))
R, _ = np.linalg.qr(rng.normal(size=(3, 3)))
E = rng.normal(size=(40, 384))
K = np.array([[200.0, 0, 200], [0, 200.0, 200], [0, 0, 1]])
pc = Percept(tick=0, cam_pos=np.array([0.3, -0.2, 1.5]), cam_rot=R, detections=(), agents=(),
             depth=np.ones((400, 400), np.float32), intrinsics=K)
atoms = dynamem._Atoms(0.99)
ids = atoms.assign(E)
ours = [*dynamem.project_to_image(P, pc), dynamem.camera_depth(P, pc), dynamem._times3(P, R), atoms.G,
        atoms.cosines_to(ids[:, None], np.ones((40, 1)), E[0] / np.linalg.norm(E[0]))]
control = [P @ R, E @ E[0]]
print(*(hashlib.sha1(b"".join(np.ascontiguousarray(a).tobytes() for a in x)).hexdigest() for x in (ours, control)))
"""


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"), reason="OpenBLAS core types are x86's")
def test_dynamem_geometry_does_not_depend_on_the_blas_kernel():
    """DynaMem's projections, back-projection and feature table are the same bits under two of OpenBLAS's CPU
    kernels (SSE3 and AVX2 + FMA), where BLAS's own products differ (the control)."""
    out = {}
    for core in ("Prescott", "Haswell"):
        env = {**os.environ, "OPENBLAS_CORETYPE": core, "OPENBLAS_VERBOSE": "0"}
        res = subprocess.run([sys.executable, "-c", _KERNEL_SCRIPT], env=env, capture_output=True, text=True,
                             cwd=ROOT, timeout=120)
        if res.returncode < 0:  # killed by a signal: an illegal instruction on a CPU without the kernel's
            pytest.skip(f"OpenBLAS's {core} kernel cannot run on this CPU")
        assert res.returncode == 0, res.stderr
        out[core] = res.stdout.split()
    if out["Prescott"][1] == out["Haswell"][1]:
        pytest.skip("this CPU's OpenBLAS gives one result for both kernels (no Haswell kernel?)")
    assert out["Prescott"][0] == out["Haswell"][0]


# ------------------------------------------------------------------------------------------------ both


@pytest.mark.parametrize("cls", [DynaMem, DovSG])
def test_params_and_records(enc, cls):
    with pytest.raises(HitmemError, match=f"unknown parameter 'bogus' for {cls.name} \\(known: "):
        cls(enc, {"bogus": 1})
    with pytest.raises(HitmemError, match="min_sim"):
        cls(enc, {"min_sim": "high"})
    m = cls(enc, {"min_sim": 0.8})
    assert m.config.min_sim == 0.8
    for p in (percept(1, [apple_face(enc)], forward_depth(box=APPLE_BOX)),
              percept(2, [apple_face(enc, 2)], forward_depth(box=APPLE_BOX)),
              percept(3, [apple_face(enc, 3)], forward_depth(box=APPLE_BOX))):
        m.observe(p, "explore")
    s = m.search("Apple")
    c = s.next()
    s.report(c, True)
    rec = s.record()
    for key in ("attempts", "found", "relocation_started", "relocation_found"):
        assert key in rec
    assert rec["attempts"] == [{"stage": "semantic", "kind": "object", "label": "Apple", "node_id": c.node_id,
                                "found": True}]
    assert s.next() is None
    with pytest.raises(RuntimeError):
        s.report(c, True)
    st = m.stats()
    assert st == m.stats() and all(isinstance(v, int) for v in st.values())
    assert set(m.timing()) == {"memory_update_ms_median"}


def test_baselines_never_import_sim():
    for name in ("dynamem", "dovsg"):
        f = ROOT / "hitmem_cli" / "methods" / f"{name}.py"
        bad = [mod for mod in _imported_modules(f, "hitmem_cli.methods") if _is_sim(mod)]
        assert not bad, f"{f.name} imports {bad}"
