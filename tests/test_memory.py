"""HitMem's hierarchical temporal memory on small synthetic point clouds (no simulator, no encoder).

Detections are built directly: surface points of boxes and cylinders, synthetic unit embeddings (carriers close to
the synthetic carrier embedding e0, objects orthogonal to it), dummy masks.
"""

from __future__ import annotations

import ast
import functools
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import synthetic

from hitmem_cli.memory import HierarchicalMemory, MemoryConfig, activeness, eta, support_score
from hitmem_cli.memory.fusion import FrameOcclusion, FusionParams, LazyTree, bidirectional_match
from hitmem_cli.memory.support import support_terms
from hitmem_cli.perception.types import AgentSighting, Detection, Percept

D = 16
ROOT = Path(__file__).resolve().parents[1]


def e(i: int) -> np.ndarray:
    v = np.zeros(D)
    v[i] = 1.0
    return v


def unit(v: np.ndarray) -> np.ndarray:
    return (v / np.linalg.norm(v)).astype(np.float32)


CARRIER_E = unit(e(0))
TABLE_E = unit(e(0) + 0.2 * e(1))  # cos to e0 ~0.98 -> carrier
CABINET_E = unit(e(0) + 0.2 * e(3))
SHELF_E = unit(e(0) + 0.2 * e(4))
CUP_E = unit(e(2) + 0.1 * e(5))  # cos to e0 = 0 -> carried
BOOK_E = unit(e(6))
BOX_E = unit(e(7))


def config(**kw) -> MemoryConfig:
    return MemoryConfig(carrier_embedding=CARRIER_E, theta_sem=0.6, **kw)


# ---------------------------------------------------------------- synthetic geometry


def rect(x0, x1, y0, y1, z, step=0.025) -> np.ndarray:
    """Horizontal rectangle of points at height z."""
    xs = np.arange(x0, x1 + 1e-9, step)
    ys = np.arange(y0, y1 + 1e-9, step)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    return np.stack([X.ravel(), Y.ravel(), np.full(X.size, z)], axis=1)


def box(lo, hi, step=0.025, faces=synthetic.ALL_FACES) -> np.ndarray:
    """Surface points of an axis-aligned box (a subset of its faces)."""
    return synthetic.box(lo, hi, step, faces)


def cup(cx, cy, z0, r=0.04, h=0.10, step=0.01) -> np.ndarray:
    """Side surface and inner bottom of a cylinder standing on z0."""
    n_a = max(8, int(2 * math.pi * r / step))
    a = np.linspace(0, 2 * math.pi, n_a, endpoint=False)
    zs = np.arange(z0, z0 + h + 1e-9, step)
    A, Z = np.meshgrid(a, zs, indexing="ij")
    side = np.stack([cx + r * np.cos(A.ravel()), cy + r * np.sin(A.ravel()), Z.ravel()], axis=1)
    bottom = rect(cx - r * 0.7, cx + r * 0.7, cy - r * 0.7, cy + r * 0.7, z0 + 0.005, step)
    return np.concatenate([side, bottom])


def table(cx=0.0, cy=0.0, w=1.2, d=0.8, top=0.75, hole=None) -> np.ndarray:
    """Table top (optionally with the hidden patch under an object removed), apron and four legs."""
    sides = ("top", "xmin", "xmax", "ymin", "ymax")
    t = box((cx - w / 2, cy - d / 2, top - 0.04), (cx + w / 2, cy + d / 2, top), faces=sides)
    if hole is not None:
        (hx0, hy0, hx1, hy1) = hole
        inside = (t[:, 0] > hx0) & (t[:, 0] < hx1) & (t[:, 1] > hy0) & (t[:, 1] < hy1) & (t[:, 2] > top - 1e-6)
        t = t[~inside]
    legs = [
        box((x - 0.02, y - 0.02, 0.0), (x + 0.02, y + 0.02, top - 0.04), faces=("xmin", "xmax", "ymin", "ymax"))
        for x in (cx - w / 2 + 0.05, cx + w / 2 - 0.05)
        for y in (cy - d / 2 + 0.05, cy + d / 2 - 0.05)
    ]
    return np.concatenate([t, *legs])


def det(points, emb, label, tick=0) -> Detection:
    pts = np.asarray(points, dtype=np.float64)
    return Detection(
        label=label,
        score=1.0,
        mask=np.zeros((2, 2), dtype=bool),
        bbox=(0, 0, 1, 1),
        points=pts,
        centroid=pts.mean(axis=0),
        embedding=np.asarray(emb, dtype=np.float32),
        pixels=len(pts),
        distance_m=1.0,
        tick=tick,
    )


CAM = np.array([0.0, -2.0, 1.6])


def look_at(cam, target) -> np.ndarray:
    """Camera-to-world rotation of a camera at cam looking at target (camera looks along -z, y up)."""
    f = np.asarray(target, float) - np.asarray(cam, float)
    f /= np.linalg.norm(f)
    x = np.cross(f, [0.0, 0.0, 1.0])
    if np.linalg.norm(x) < 1e-9:
        return np.eye(3)  # straight down
    x /= np.linalg.norm(x)
    y = np.cross(x, f)
    return np.stack([x, y, -f], axis=1)


def percept(tick, dets=(), agents=(), cam=CAM, rot=None) -> Percept:
    """A percept whose camera looks at the centre of its detections (or straight down) unless rot is given."""
    cam = np.asarray(cam, float)
    if rot is None:
        rot = look_at(cam, np.concatenate([d.points for d in dets]).mean(axis=0)) if dets else np.eye(3)
    return Percept(tick=tick, cam_pos=cam, cam_rot=rot, detections=tuple(dets), agents=tuple(agents))


def by_label(mem: HierarchicalMemory, label: str):
    found = [n for n in mem if n.label == label]
    assert len(found) == 1, (label, [n.summary() for n in found])
    return found[0]


# ---------------------------------------------------------------- carrier -> carried edges


def test_cup_on_table_gets_table_edge():
    mem = HierarchicalMemory(config())
    t = table(hole=(-0.05, -0.05, 0.05, 0.05))  # the patch under the cup is never seen
    st = mem.update(percept(1, [det(t, TABLE_E, "DiningTable"), det(cup(0, 0, 0.75), CUP_E, "Cup")]))
    assert st.created == 2 and st.fused == 0
    tab, c = by_label(mem, "DiningTable"), by_label(mem, "Cup")
    assert tab.is_carrier and not c.is_carrier
    assert c.parent == tab.id and [n.id for n in mem.children(tab.id)] == [c.id]
    assert mem.carried() == [c] and mem.carriers() == [tab] and not mem.unassigned
    terms = support_terms(c.points, tab.points)
    assert terms.r_p > 0.95 and terms.r_c > 0.95 and terms.r_v > 0.9 and terms.s_h > 0.9
    assert support_score(c.points, tab.points) == pytest.approx(terms.score) and terms.score > 0.9


def cabinet(shelf_z=0.45):
    """A box-shaped cabinet (open front) with an interior shelf of which only the front strip is visible,
    with the patch under the cup hidden."""
    lo, hi = np.array([1.0, 0.0, 0.0]), np.array([1.6, 0.45, 0.9])
    walls = [
        box(lo, (lo[0] + 0.02, hi[1], hi[2]), faces=("xmin", "xmax")),  # left
        box((hi[0] - 0.02, lo[1], lo[2]), hi, faces=("xmin", "xmax")),  # right
        box((lo[0], hi[1] - 0.02, lo[2]), hi, faces=("ymin", "ymax")),  # back
        box((lo[0], lo[1], hi[2] - 0.02), hi, faces=("top", "bottom")),  # top board
        box(lo, (hi[0], hi[1], 0.02), faces=("top",)),  # floor board
    ]
    shelf = rect(1.02, 1.58, 0.0, 0.43, shelf_z)
    cx, cy = 1.3, 0.2
    keep = (shelf[:, 1] < 0.15) & ~((np.abs(shelf[:, 0] - cx) < 0.07) & (np.abs(shelf[:, 1] - cy) < 0.07))
    return np.concatenate([*walls, shelf[keep]]), (cx, cy, shelf_z)


def test_cup_inside_cabinet_gets_cabinet():
    mem = HierarchicalMemory(config())
    cab_pts, (cx, cy, sz) = cabinet()
    mem.update(percept(1, [det(cab_pts, CABINET_E, "Cabinet"), det(table(), TABLE_E, "DiningTable")]))
    mem.update(percept(2, [det(cup(cx, cy, sz), CUP_E, "Cup")]))
    cab, c = by_label(mem, "Cabinet"), by_label(mem, "Cup")
    assert c.parent == cab.id
    terms = support_terms(c.points, cab.points)
    # the shelf level is found from its visible strip; the walls (vertical) are not mistaken for support
    assert terms.support_height == pytest.approx(sz, abs=0.01) and terms.r_p > 0.9 and terms.r_c == 1.0
    assert terms.score > 0.7


def test_floating_cup_unassigned_until_a_carrier_appears_under_it():
    mem = HierarchicalMemory(config())
    mem.update(percept(1, [det(table(), TABLE_E, "DiningTable"), det(cup(0.1, 0.0, 1.25), CUP_E, "Cup")]))
    c = by_label(mem, "Cup")
    assert c.parent is None and mem.unassigned == {c.id}
    terms = support_terms(c.points, by_label(mem, "DiningTable").points)
    assert terms.r_p < 0.01 and terms.r_v == 0.0 and terms.score < 0.5  # 0.35 from coverage alone
    # a wall shelf at the cup's bottom, seen later; the cup itself is not seen again
    shelf = box((-0.2, -0.15, 1.22), (0.4, 0.15, 1.25), faces=("top", "ymin"))
    st = mem.update(percept(2, [det(shelf, SHELF_E, "Shelf")]))
    sh = by_label(mem, "Shelf")
    assert st.assigned == 1 and c.parent == sh.id and not mem.unassigned
    assert [n.id for n in mem.children(sh.id)] == [c.id]


# ---------------------------------------------------------------- fusion


def test_object_moved_by_one_metre_is_not_fused():
    mem = HierarchicalMemory(config())
    t = table(w=2.4)
    mem.update(percept(1, [det(t, TABLE_E, "DiningTable"), det(cup(-0.5, 0, 0.75), CUP_E, "Cup")]))
    old = [n for n in mem if n.label == "Cup"][0]
    st = mem.update(percept(9, [det(t, TABLE_E, "DiningTable"), det(cup(0.5, 0, 0.75), CUP_E, "Cup")]))
    cups = [n for n in mem if n.label == "Cup"]
    assert len(cups) == 2 and st.created == 1 and st.fused == 1  # the table fused, the cup did not
    assert old.last_seen == 1 and old.n_obs == 1  # the stale node stays (retrieval prunes it after verifying)
    new = [n for n in cups if n.id != old.id][0]
    assert np.linalg.norm(new.position - old.position) == pytest.approx(1.0, abs=0.01)
    assert new.parent == old.parent == by_label(mem, "DiningTable").id


def test_reobservation_from_a_new_view_is_fused():
    rng = np.random.default_rng(0)
    cfg = config(scene_area_m2=10.0)
    mem = HierarchicalMemory(cfg)
    pts = cup(0.2, 0.1, 0.75)
    mem.update(percept(1, [det(table(), TABLE_E, "DiningTable"), det(pts, CUP_E, "Cup")]))
    c = by_label(mem, "Cup")
    assert mem.activeness(c, 11) == pytest.approx(math.exp(-0.1 * 10))
    view2 = pts[rng.random(len(pts)) < 0.7]  # another view: a different 70% of the surface
    view2 = view2 + np.array([0.003, -0.004, 0.0]) + rng.normal(0, 0.005, view2.shape)  # 5 mm shift + jitter
    f2 = unit(CUP_E + 0.05 * rng.normal(size=D))
    st = mem.update(percept(11, [det(view2, f2, "Mug")], cam=(0.5, -1.8, 1.5)))
    assert st.fused == 1 and st.created == 0 and len(mem) == 2
    assert c.n_obs == 2 and c.last_seen == 11 and mem.activeness(c, 11) == 1.0
    assert np.linalg.norm(c.feature) == pytest.approx(1.0, abs=1e-5)
    expect = unit(1 * CUP_E + f2)  # observation-count-weighted mean, re-normalised
    assert np.allclose(c.feature, expect, atol=1e-5)
    assert c.label_counts == {"Cup": 1, "Mug": 1} and c.label == "Cup"


def test_small_object_beside_a_large_one_stays_separate():
    # same embedding for all three, so only geometry (the backward score) can keep them apart
    mem = HierarchicalMemory(config())
    big = box((0.0, 0.0, 0.0), (1.0, 0.6, 0.8))
    mem.update(percept(1, [det(big, BOX_E, "Box")]))
    small = box((1.0, 0.2, 0.0), (1.12, 0.32, 0.12), step=0.01)  # touching the big one's side
    book = box((0.3, 0.2, 0.8), (0.5, 0.35, 0.83), step=0.01)  # flat, lying on its top
    st = mem.update(percept(2, [det(small, BOX_E, "Box"), det(book, BOX_E, "Box"), det(big, BOX_E, "Box")]))
    assert len(mem) == 3 and st.created == 2 and st.fused == 1
    # the flat book is fully "explained" forward by the big top (one-way ICP would swallow it); backward rejects
    big_node = max(mem, key=lambda n: len(n.points))
    rot = look_at(CAM, np.concatenate([small, book, big]).mean(axis=0))
    occ = FrameOcclusion(CAM, [small, book, big], 0.025, 0.05, cam_rot=rot, fov_deg=90.0)
    r = bidirectional_match(book, big_node.points, big_node.tree, FusionParams(), occ, LazyTree(book))
    assert r.forward >= 0.95 and r.backward > 0.3 and not r.accepted and r.reason == "backward"
    r = bidirectional_match(small, big_node.points, big_node.tree, FusionParams(), occ, LazyTree(small))
    assert not r.accepted


def test_opposite_view_of_a_box_fuses_thanks_to_visibility():
    # dimensions chosen so the shared top alone gives S_fwd >= 0.6, while the old front face (hidden from the
    # new camera behind the box) is > 30% of the node: without the visibility rule the backward score rejects
    lo, hi = (0.0, 0.0, 0.0), (0.4, 0.3, 0.24)
    front = box(lo, hi, step=0.02, faces=("top", "ymin"))  # seen from -y
    back = box(lo, hi, step=0.02, faces=("top", "ymax"))  # seen from +y
    cam_back = np.array([0.2, 2.0, 1.5])
    for vis, fused in ((True, True), (False, False)):
        mem = HierarchicalMemory(config(bwd_visibility=vis, same_box_overlap=1.0))
        mem.update(percept(1, [det(front, BOX_E, "Box")], cam=(0.2, -2.0, 1.5)))
        st = mem.update(percept(2, [det(back, BOX_E, "Box")], cam=cam_back))
        assert (st.fused == 1) is fused, (vis, st)
        assert len(mem) == (1 if fused else 2)


def test_partial_view_cut_by_the_image_border_fuses():
    full = table()  # top 1.2 x 0.8 at z = 0.75, x in [-0.6, 0.6]
    cam, rot = np.array([0.6, 0.0, 0.95]), np.eye(3)  # straight down, 0.2 m above the top edge: a 0.4 m square
    part = full[~FrameOcclusion(cam, [], 0.025, 0.05, cam_rot=rot, fov_deg=90.0).out_of_view(full)]
    assert 50 < len(part) < len(full) / 4
    for fov, fused in ((90.0, True), (None, False)):  # without the frustum the cut-off table looks unexplained
        mem = HierarchicalMemory(config(fov_deg=fov, same_box_overlap=1.0))
        mem.update(percept(1, [det(full, TABLE_E, "DiningTable")]))
        st = mem.update(percept(2, [det(part, TABLE_E, "DiningTable")], cam=cam, rot=rot))
        assert (st.fused == 1) is fused, (fov, st)
        assert len(mem) == (1 if fused else 2)


def test_zbuffer_hides_points_behind_any_surface_and_outside_the_image():
    # camera at the origin looking along -y (world), 100 x 100 px, 90 deg; a wall (not a detection) 1 m away
    # fills the half of the image that sees world x < 0 (the camera's +x is the world's -x); the other half sees
    # nothing (depth 0)
    rot = look_at((0.0, 0.0, 0.0), (0.0, -1.0, 0.0))
    K = np.array([[50.0, 0.0, 50.0], [0.0, 50.0, 50.0], [0.0, 0.0, 1.0]])
    depth = np.zeros((100, 100), np.float32)
    depth[:, 50:] = 1.0
    occ = FrameOcclusion(np.zeros(3), [], 0.025, 0.05, cam_rot=rot, depth=depth, intrinsics=K)
    q = np.array([[-0.5, -2.0, 0.0],   # behind the wall: hidden
                  [-0.2, -0.9, 0.0],   # in front of the wall: seen
                  [0.5, -2.0, 0.0],    # the other side, nothing in the way: seen
                  [3.0, -1.0, 0.0],    # outside the 90 deg view: hidden
                  [0.0, 1.0, 0.0]])    # behind the camera: hidden
    assert occ.hidden(q).tolist() == [True, False, False, True, True]
    no_occ = FrameOcclusion(np.zeros(3), [], 0.025, 0.05, cam_rot=rot, depth=depth, intrinsics=K, occlusion=False)
    assert no_occ.hidden(q).tolist() == [False, False, False, True, True]
    # without the depth image only detected surfaces occlude: the wall is not one
    assert not FrameOcclusion(np.zeros(3), [], 0.025, 0.05, cam_rot=rot, fov_deg=90.0).hidden(q[:1]).any()


def test_the_near_tree_gives_cKDTree_distances_bit_for_bit():
    # the scores' trees: the same distances as scipy's, on noisy clouds and on grids whose points lie exactly
    # eps apart (the bound is strict in both), in float64 whatever the query's dtype; an empty set finds nothing
    from scipy.spatial import cKDTree

    from hitmem_cli.memory.fusion import NearTree

    rng = np.random.default_rng(3)
    grid = box((0.0, 0.0, 0.0), (0.3, 0.2, 0.25), step=0.05)
    for data, q in [(rng.normal(0, 0.2, (700, 3)), rng.normal(0, 0.2, (300, 3))),
                    (grid, grid + np.array([0.0, 0.0, 0.05])), (grid, (grid + 0.025).astype(np.float32))]:
        for k, ub in [(1, 0.05), (1, np.inf), (3, 0.08)]:
            want = cKDTree(data).query(np.asarray(q, np.float64), k=k, distance_upper_bound=ub)[0]
            got = NearTree(data).query(q, k=k, distance_upper_bound=ub)[0]
            assert got.dtype == np.float64 and np.array_equal(got, want), (k, ub)
    assert np.isinf(NearTree(np.zeros((0, 3))).query(grid, k=1, distance_upper_bound=0.05)[0]).all()
    assert NearTree(grid).query(np.zeros((0, 3)), k=1, distance_upper_bound=0.05)[0].shape == (0,)


def test_merge_adds_only_points_in_unoccupied_voxels_and_keeps_the_keys():
    from hitmem_cli.memory.fusion import merge_points, voxel_keys
    v = 0.025
    node = box((0.0, 0.0, 0.0), (0.3, 0.2, 0.25), step=v) + v / 2  # one point per voxel centre
    keys = np.unique(voxel_keys(node, v))
    pts, vox, added, k = merge_points(node, keys, node + 0.004, v, 3000)  # a few mm off: the same voxels
    assert added == 0 and pts is node and vox == v
    grown = node + np.array([0.0, 0.0, 0.1])  # 10 cm up: the top 4 voxel layers are new
    pts, vox, added, k = merge_points(node, keys, grown, v, 3000)
    assert 0 < added < len(grown) and len(pts) == len(node) + added
    assert np.array_equal(k, np.unique(voxel_keys(pts, v)))
    pts, vox, added, k = merge_points(node, keys, grown, v, 400)  # over the cap: re-voxelised coarser
    assert len(pts) <= 400 and vox > v and np.array_equal(k, np.unique(voxel_keys(pts, vox)))


def test_icp_refines_a_misaligned_reobservation():
    # a 4.5 cm pose error on a box: identity already passes (every point is within eps = 5 cm) but would add ~30%
    # "new" points (a smeared copy), so open3d ICP runs, finds the offset, and the merge is aligned
    pts = box((0.0, 0.0, 0.0), (0.3, 0.2, 0.25), step=0.01)
    shift = np.array([0.045, 0.0, 0.0])
    from scipy.spatial import cKDTree

    r = bidirectional_match(pts + shift, pts, cKDTree(pts), FusionParams(), None)
    assert r.icp_ran and r.accepted and r.forward > 0.95
    assert np.allclose(r.transform[:3, 3], -shift, atol=0.01)
    assert np.abs(r.aligned - pts).max() < 0.01 and r.novel_fraction < 0.1
    never = bidirectional_match(pts + shift, pts, cKDTree(pts), FusionParams(icp_refine="never"), None)
    assert not never.icp_ran and never.novel_fraction > 0.2  # identity only: would merge a smeared copy


def test_a_discarded_icp_transform_leaves_the_identity_scores(monkeypatch):
    # an ambiguous pair (a box and its copy slid 16 cm: forward about 0.5) runs ICP; a transform too big to be a
    # re-observation is discarded, and the verdict is what ICP returning the identity gives, marked as having run
    from scipy.spatial import cKDTree

    from hitmem_cli.memory import fusion

    pts = box((0.0, 0.0, 0.0), (0.3, 0.2, 0.25), step=0.01)
    moved = pts + np.array([0.16, 0.0, 0.0])
    monkeypatch.setattr(fusion, "icp_transform", lambda *a: np.eye(4))
    ident = bidirectional_match(moved, pts, cKDTree(pts), FusionParams(), None)
    assert ident.icp_ran and 0.4 <= ident.forward < 0.6 and ident.backward < 1.0  # inside the band, both scored
    slide = np.eye(4)
    slide[0, 3] = -0.3  # 30 cm: more than icp_max_shift_m
    monkeypatch.setattr(fusion, "icp_transform", lambda *a: slide)
    r = bidirectional_match(moved, pts, cKDTree(pts), FusionParams(), None)
    assert r.icp_ran and np.array_equal(r.transform, np.eye(4)) and np.array_equal(r.aligned, moved)
    assert (r.forward, r.backward, r.accepted, r.novel_fraction) == (
        ident.forward, ident.backward, ident.accepted, ident.novel_fraction)


def test_semantic_veto():
    mem = HierarchicalMemory(config())
    pts = cup(0, 0, 0.0)
    mem.update(percept(1, [det(pts, CUP_E, "Cup")]))
    st = mem.update(percept(2, [det(pts, BOOK_E, "Book")]))  # cos = 0 < fuse_min_cos
    assert st.created == 1 and len(mem) == 2


# ---------------------------------------------------------------- decay and trajectory


def test_decay_values():
    assert eta(0.0) == 1.0 and eta(20.0) == 1.0 and eta(80.0) == 4.0 and eta(30.0, 10.0) == 3.0
    assert activeness(5, 5, 0.1) == 1.0 and activeness(3, 5, 0.1) == 1.0  # never above 1
    assert activeness(15, 5, 0.1) == pytest.approx(math.exp(-1.0))
    mem = HierarchicalMemory(config(scene_area_m2=40.0))  # eta = 2 -> lambda = 0.05
    mem.update(percept(10, [det(table(), TABLE_E, "DiningTable"), det(cup(0, 0, 0.75), CUP_E, "Cup")]))
    tab, c = by_label(mem, "DiningTable"), by_label(mem, "Cup")
    assert mem.eta() == 2.0 and mem.decay_rate(c) == pytest.approx(0.05) and mem.decay_rate(tab) == 0.0
    for t in (10, 30, 1000, 10**6):
        assert mem.activeness(tab, t) == 1.0
        assert mem.activeness(c, t) == pytest.approx(math.exp(-0.05 * (t - 10)))
    assert np.allclose(mem.activeness_many([tab.id, c.id], 30), [1.0, math.exp(-1.0)])
    # measured mapped area: hull of node box corners and camera positions
    mem2 = HierarchicalMemory(config())
    mem2.update(percept(1, [det(table(), TABLE_E, "DiningTable")], cam=(0.0, -2.0, 1.5)))
    mem2.update(percept(2, [det(table(cx=8.0, cy=6.0), TABLE_E, "DiningTable")], cam=(8.0, 4.0, 1.5)))
    area = mem2.mapped_area_m2()
    corners = [(x, y) for cx, cy in ((0, 0), (8, 6)) for x in (cx - 0.6, cx + 0.6) for y in (cy - 0.4, cy + 0.4)]
    cams = [(0.0, -2.0), (8.0, 4.0)]  # where the camera stood
    from scipy.spatial import ConvexHull

    assert area == pytest.approx(ConvexHull(np.array(corners + cams)).volume, rel=1e-3) and area > 20.0
    assert mem2.eta() == pytest.approx(max(1.0, area / 20.0))


def test_trajectory_ordered_by_tick_even_when_out_of_order():
    mem = HierarchicalMemory(config())
    mem.update(percept(10, agents=[AgentSighting(np.array([1.0, 0, 0]), 10), AgentSighting(np.array([0.5, 0, 0]), 7)]))
    mem.update(percept(4, agents=[AgentSighting(np.array([0.0, 0, 0]), 4)]))
    mem.update(percept(12, agents=[AgentSighting(np.array([2.0, 0, 0]), 12)]))
    ticks = [t for t, _ in mem.trajectory]
    assert ticks == [4, 7, 10, 12]
    assert [p[0] for _, p in mem.trajectory] == [0.0, 0.5, 1.0, 2.0]
    a = mem.trajectory_activeness(12)
    assert np.all(np.diff(a) > 0) and a[-1] == 1.0  # chronological order == increasing activeness
    assert mem.now == 12


# ---------------------------------------------------------------- prune and queries


def test_prune_removes_edges_and_reparents_children():
    mem = HierarchicalMemory(config())
    counter = box((-1.0, -0.4, 0.0), (1.0, 0.4, 0.9), faces=("top", "ymin"))
    counter = counter[~((np.abs(counter[:, 0]) < 0.15) & (np.abs(counter[:, 1]) < 0.1) & (counter[:, 2] > 0.89))]
    board = box((-0.15, -0.1, 0.9), (0.15, 0.1, 0.92), faces=("top", "ymin"))
    board = board[~((np.abs(board[:, 0]) < 0.05) & (np.abs(board[:, 1]) < 0.05) & (board[:, 2] > 0.915))]
    mem.update(
        percept(
            1,
            [
                det(counter, TABLE_E, "CounterTop"),
                det(board, SHELF_E, "CuttingBoard"),
                det(cup(0, 0, 0.92), CUP_E, "Cup"),
                det(cup(0.6, 0.1, 0.9), CUP_E, "Mug"),
            ],
        )
    )
    ctr, brd, c, m = (by_label(mem, x) for x in ("CounterTop", "CuttingBoard", "Cup", "Mug"))
    assert c.parent == brd.id and m.parent == ctr.id
    removed = mem.prune(brd.id)
    assert removed.id == brd.id and brd.id not in mem and len(mem) == 3
    assert c.parent == ctr.id and {n.id for n in mem.children(ctr.id)} == {c.id, m.id}  # re-parented
    mem.prune(m.id)
    assert [n.id for n in mem.children(ctr.id)] == [c.id]
    mem.prune(ctr.id)
    assert c.parent is None and mem.unassigned == {c.id}  # no carrier left: unassigned
    with pytest.raises(KeyError):
        mem.prune(ctr.id)
    assert mem.update(percept(2)).pruned == 3


def _rows_view(mem) -> dict[int, tuple]:
    rows = mem.feature_rows()
    return {int(rows.ids[r]): (tuple(rows.F[r]), rows.last[r], bool(rows.carrier[r])) for r in rows.select()}


def _nodes_view(mem) -> dict[int, tuple]:
    return {n.id: (tuple(n.feature.astype(np.float64)), float(n.last_seen), n.is_carrier) for n in mem}


def _dots_are_fresh(mem, q) -> bool:
    from hitmem_cli.memory.graph import row_dots
    rows = mem.feature_rows()
    return np.array_equal(rows.dots(q), row_dots(rows.F[: rows.n], q))  # kept products = a full product


def test_feature_rows_follow_create_fuse_flip_and_prune():
    mem = HierarchicalMemory(MemoryConfig(carrier_embedding=CARRIER_E, theta_sem=0.45))
    assert mem.feature_rows().dots(CUP_E).shape == (0,)
    mem.update(percept(1, [det(table(), TABLE_E, "DiningTable"), det(cup(0.3, 0.1, 0.75), CUP_E, "Cup"),
                           det(cup(-0.3, 0.1, 0.75), CUP_E, "Mug")]))
    assert _rows_view(mem) == _nodes_view(mem) and len(_rows_view(mem)) == 3 and _dots_are_fresh(mem, CUP_E)
    # the cup seen again with a carrier-like feature (cos 0.45 to its own): fused (T_last and F change), and the
    # mean feature (cos 0.53 to the carrier prompt) promotes it to a carrier
    mem.update(percept(5, [det(cup(0.3, 0.1, 0.75), unit(2 * e(0) + CUP_E), "Cup")]))
    c = by_label(mem, "Cup")
    assert c.last_seen == 5 and c.is_carrier and _rows_view(mem) == _nodes_view(mem) and _dots_are_fresh(mem, CUP_E)
    mem.prune(by_label(mem, "Mug").id)
    assert _rows_view(mem) == _nodes_view(mem) and len(_rows_view(mem)) == 2
    mem.update(percept(6, [det(cup(-0.3, 0.1, 0.75), CUP_E, "Mug")]))  # takes the freed row again
    assert _rows_view(mem) == _nodes_view(mem) and mem.feature_rows().n == 3 and _dots_are_fresh(mem, CUP_E)


def test_feature_rows_scores_do_not_depend_on_the_other_rows():
    from hitmem_cli.memory.graph import row_dots
    rng = np.random.default_rng(3)
    F = rng.standard_normal((300, 384)).astype(np.float32).astype(np.float64)
    q = rng.standard_normal(384)
    full = row_dots(F, q)
    for _ in range(20):
        idx = rng.choice(300, int(rng.integers(1, 300)), replace=False)
        assert np.array_equal(row_dots(np.ascontiguousarray(F[idx]), q), full[idx])


def test_queries_and_summary():
    mem = HierarchicalMemory(config())
    mem.update(percept(3, [det(table(), TABLE_E, "DiningTable"), det(cup(0.3, 0.1, 0.75), CUP_E, "Cup")]))
    tab, c = by_label(mem, "DiningTable"), by_label(mem, "Cup")
    rows = mem.feature_rows()
    sel = rows.select()
    assert sorted(rows.ids[sel]) == [tab.id, c.id] and rows.F.shape[1] == D and rows.F.dtype == np.float64
    assert list(rows.ids[rows.select(carriers=True)]) == [tab.id] and list(rows.ids[rows.select(False)]) == [c.id]
    assert list(rows.ids[rows.rows_of([c.id, tab.id, c.id])]) == [c.id, tab.id]  # each once, in the order given
    assert np.array_equal(rows.F[sel][list(rows.ids[sel]).index(c.id)], c.feature.astype(np.float64))
    assert [n.id for n in mem.nodes_near((0.3, 0.1, 0.8), 0.06)] == [c.id, tab.id]  # inside the cup's box first
    assert [n.id for n in mem.nodes_near((0.0, 0.0, 0.8), 0.2, role="carrier")] == [tab.id]
    assert mem.nodes_near((5.0, 5.0, 0.0), 0.5) == []
    d = mem.to_dict()
    assert d["n_nodes"] == 2 and d["n_edges"] == 1 and d["tree"] == {f"{tab.id}:DiningTable": [f"{c.id}:Cup"]}
    assert len(mem) == 2 and set(mem.nodes) == {tab.id, c.id}
    with pytest.raises(TypeError):
        mem.nodes[99] = tab  # read-only view


def test_config_needs_a_carrier_test():
    with pytest.raises(ValueError, match="carrier_embedding"):
        HierarchicalMemory(MemoryConfig())
    with pytest.raises(ValueError):
        MemoryConfig(carrier_embedding=CARRIER_E, icp_refine="sometimes")
    mem = HierarchicalMemory(MemoryConfig(is_carrier=lambda f: float(f[0]) > 0.5))
    mem.update(percept(1, [det(table(), TABLE_E, "DiningTable")]))
    assert len(mem.carriers()) == 1


def test_role_flip_rewires_locally():
    mem = HierarchicalMemory(config(carrier_min_footprint_m2=0))  # the semantic test alone decides here
    mem.update(percept(1, [det(table(), TABLE_E, "DiningTable"), det(cup(0, 0, 0.75), CUP_E, "Cup")]))
    tab, c = by_label(mem, "DiningTable"), by_label(mem, "Cup")
    f = unit(0.3 * e(0) + 0.95 * e(1))  # similar enough to fuse (cos 0.48), far from the carrier prompt (0.3)
    for k in range(2, 8):  # the table keeps being perceived as something that is not a carrier
        mem.update(percept(k, [det(table(), f, "Box")]))
    assert not tab.is_carrier and c.parent is None and c.id in mem.unassigned and tab.id in mem.unassigned


def test_size_prior_makes_furniture_sized_nodes_carriers():
    sink = box((1.0, 0.0, 0.0), (1.9, 0.6, 0.9), faces=("top", "ymin", "xmin", "xmax"))  # 0.54 m^2, 0.9 m
    pillow = box((0.0, 0.0, 0.5), (0.45, 0.45, 0.64), faces=("top", "ymin"))  # 0.2 m^2 but 0.14 m tall
    for prior, roles in ((0.15, (True, False)), (0.0, (False, False))):
        mem = HierarchicalMemory(config(carrier_min_footprint_m2=prior))
        mem.update(percept(1, [det(sink, BOOK_E, "Sink"), det(pillow, BOX_E, "Pillow")]))
        assert (by_label(mem, "Sink").is_carrier, by_label(mem, "Pillow").is_carrier) == roles, prior


# ---------------------------------------------------------------- honesty rule


def test_memory_never_imports_sim():
    for path in sorted((ROOT / "hitmem_cli" / "memory").glob("*.py")):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                names = [("." * node.level) + (node.module or "")]
            else:
                continue
            for n in names:
                assert not (n.startswith("hitmem_cli.sim") or n.startswith("..sim") or n == ".."), (path.name, n)
                assert "perception.embeddings" not in n, (path.name, n)
    code = (
        "import sys, hitmem_cli.memory as m; bad = [k for k in sys.modules if k.startswith('hitmem_cli.sim') "
        "or k.startswith('hitmem_cli.perception')]; print(bad); sys.exit(1 if bad else 0)"
    )
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr


# ---------------------------------------------------------------- cost does not grow with the graph


@functools.lru_cache(maxsize=1)
def scene_geometry() -> tuple[tuple[np.ndarray, np.ndarray, str], ...]:
    """A table with 9 objects of ~500-1000 points each: (points, embedding, label) per instance."""
    items = [(table(w=1.6, d=0.9), TABLE_E, "DiningTable")]
    sizes = [
        (0.10, 0.10, 0.10),
        (0.14, 0.10, 0.08),
        (0.12, 0.12, 0.15),
        (0.08, 0.08, 0.20),
        (0.20, 0.15, 0.05),
        (0.10, 0.16, 0.12),
        (0.15, 0.15, 0.10),
        (0.09, 0.12, 0.09),
        (0.12, 0.08, 0.14),
    ]
    for k, s in enumerate(sizes):
        x, y = -0.6 + 0.3 * (k % 5), -0.2 + 0.4 * (k // 5)
        pts = box((x, y, 0.75), (x + s[0], y + s[1], 0.75 + s[2]), step=0.01)
        items.append((pts, unit(e(8 + k % 8) + 0.01 * k), f"Obj{k}"))
    return tuple(items)


def scene_frame(rng, tick, jitter=0.003, keep=0.8):
    """The scene as one 10-detection frame: each instance a random 80% of its points, jittered 3 mm."""
    out = []
    for pts, emb, label in scene_geometry():
        p = pts[rng.random(len(pts)) < keep]
        out.append(det(p + rng.normal(0, jitter, p.shape), emb, label, tick))
    return out


def background(mem, n, rng):
    """n synthetic nodes (half carriers) spread over 20 x 20 m, away from the scene at the origin."""
    g = np.arange(-10.2, 10.2, 0.6)  # a 0.6 m lattice: boxes never touch, so none fuse with another
    cells = [(x, y) for x in g for y in g if not (abs(x) < 3 and abs(y) < 3)]
    dets = []
    for k in rng.permutation(len(cells))[:n]:
        x, y = cells[k]
        is_c = len(dets) % 2 == 0
        s = 0.5 if is_c else 0.12
        pts = box((x, y, 0.0), (x + s, y + s, s), step=0.04 if is_c else 0.02)
        emb = unit(e(0) + 0.2 * e(1 + len(dets) % 3)) if is_c else unit(e(8 + len(dets) % 8))
        dets.append(det(pts, emb, "BgCarrier" if is_c else "BgObject"))
    for i in range(0, n, 25):
        mem.update(percept(0, dets[i : i + 25], cam=(0.0, 0.0, 1.5)))
    assert len(mem) == n


def test_update_cost_does_not_grow_with_graph_size():
    results = {}
    for n_bg in (50, 200, 1000):
        rng = np.random.default_rng(1)
        mem = HierarchicalMemory(config())
        background(mem, n_bg, np.random.default_rng(2))
        first = mem.update(percept(1, scene_frame(rng, 1)))
        assert first.created == 10
        stats = [mem.update(percept(t, scene_frame(rng, t))) for t in range(2, 17)]
        assert all(s.fused == 10 and s.created == 0 for s in stats), [(s.fused, s.created) for s in stats]
        results[n_bg] = (first, stats, len(mem))
        tab = by_label(mem, "DiningTable")
        assert len(mem.children(tab.id)) == 9
    base = float(np.median([s.ms for s in results[50][1]]))
    for n_bg, (first, stats, n) in results.items():
        ms = [s.ms for s in stats]
        print(
            f"\n[memory] {n_bg:5d} background nodes ({n} total): create frame {first.ms:.2f} ms, "
            f"update median {np.median(ms):.2f} ms = {np.median(ms) / base:.2f}x the 50-node cost "
            f"(p90 {np.percentile(ms, 90):.2f}), "
            f"icp_evals/frame {stats[0].icp_evals}, icp_runs/frame {np.mean([s.icp_runs for s in stats]):.1f}"
        )
    # structural: the per-detection candidate and ICP work is the same whatever the graph size
    ref = results[50][1]
    for n_bg in (200, 1000):
        got = results[n_bg][1]
        assert [s.icp_evals for s in got] == [s.icp_evals for s in ref]
        assert [s.candidates for s in got] == [s.candidates for s in ref]
        assert results[n_bg][0].icp_evals == results[50][0].icp_evals


def test_update_timing_is_measured(capsys):
    """A quick single-size timing, kept separate so a slow CI machine only prints (never asserts) it."""
    rng = np.random.default_rng(3)
    mem = HierarchicalMemory(config())
    mem.update(percept(1, scene_frame(rng, 1)))
    t0 = time.perf_counter()
    ms = [mem.update(percept(t, scene_frame(rng, t))).ms for t in range(2, 12)]
    wall = (time.perf_counter() - t0) * 1e3 / 10
    with capsys.disabled():
        print(f"\n[memory] 10-detection frame: median {np.median(ms):.2f} ms (wall incl. test overhead {wall:.2f} ms)")


def test_two_sides_of_a_draped_towel_fuse_by_their_shared_box():
    """A towel over a bar seen from the front (front panel and the fold), then from behind (the back panel, 6 cm
    away): almost no shared surface, so ICP cannot match, but the second view lies inside the first one's box."""
    xs, zs = np.meshgrid(np.arange(0.0, 0.5, 0.02), np.arange(0.3, 0.9, 0.02), indexing="ij")
    panel = np.stack([xs.ravel(), np.zeros(xs.size), zs.ravel()], axis=1)
    fold = rect(0.0, 0.5, 0.0, 0.06, 0.9, step=0.02)
    front, back = np.concatenate([panel, fold]), panel + [0, 0.06, 0]
    for rule, nodes in ((0.5, 1), (1.0, 2)):  # with the rule one node; with it off (1.0) two: the rule did it
        mem = HierarchicalMemory(config(same_box_overlap=rule))
        mem.update(percept(1, [det(front, BOOK_E, "Towel")], cam=(0.25, -1.0, 1.2)))
        mem.update(percept(2, [det(back, BOOK_E, "Towel")], cam=(0.25, 1.0, 1.2)))
        assert len(mem) == nodes, rule


def test_two_same_label_objects_side_by_side_stay_apart():
    mem = HierarchicalMemory(config())
    mem.update(percept(1, [det(cup(0.0, 0.0, 0.75), CUP_E, "Cup")]))
    mem.update(percept(2, [det(cup(0.1, 0.0, 0.75), CUP_E, "Cup")]))  # touching, not overlapping
    assert len(mem) == 2


def test_a_towel_hanging_over_a_bar_gets_the_holder_edge():
    """The bar holds the towel from above its middle: the hanging form of the support terms applies."""
    posts = np.concatenate([box((x, 0.0, 0.0), (x + 0.03, 0.03, 1.2), step=0.02) for x in (0.0, 0.57)])
    bar = box((0.0, 0.0, 1.17), (0.6, 0.03, 1.2), step=0.01)
    holder = np.concatenate([posts, bar, rect(0.0, 0.6, -0.05, 0.08, 0.02)])
    xs, zs = np.meshgrid(np.arange(0.06, 0.54, 0.02), np.arange(0.55, 1.2, 0.02), indexing="ij")
    towel = np.concatenate([np.stack([xs.ravel(), np.full(xs.size, y), zs.ravel()], axis=1) for y in (-0.01, 0.04)])
    terms = support_terms(towel, holder)
    assert terms.score > 0.5 and abs(terms.support_height - 1.2) < 0.03
    mem = HierarchicalMemory(config())
    mem.update(percept(1, [det(holder, TABLE_E, "TowelHolder"), det(towel, BOOK_E, "Towel")]))
    assert by_label(mem, "Towel").parent == by_label(mem, "TowelHolder").id
    # a cup on a table still scores on its bottom, and a floating cup still gets nothing from the hanging form
    assert support_terms(cup(0, 0, 0.75), table()).support_height == pytest.approx(0.75, abs=0.02)
    assert support_score(cup(0, 0, 1.25), table()) < 0.5
