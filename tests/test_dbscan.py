"""memory.dbscan gives open3d's cluster_dbscan labels, on both of its paths."""

import numpy as np
import open3d as o3d
import pytest

from hitmem_cli.memory import dbscan
from hitmem_cli.memory.dbscan import dbscan_labels
from hitmem_cli.methods.conceptgraphs import largest_cluster


def open3d_labels(points, eps, min_points):
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(points, dtype=np.float64)))
    return np.asarray(pc.cluster_dbscan(eps=eps, min_points=min_points, print_progress=False))


def clouds(seed, count):
    """Noise, blobs, voxel grids with exact ties at eps, duplicated points, a flat grid."""
    rng = np.random.default_rng(seed)
    for t in range(count):
        n = int(rng.integers(1, 400))
        kind = t % 5
        if kind == 0:
            p = rng.random((n, 3)) * rng.uniform(0.1, 1.5)
        elif kind == 1:
            p = np.round(rng.random((n, 3)) * 20) * 0.025
        elif kind == 2:
            c = rng.random((6, 3))
            p = c[rng.integers(0, 6, n)] + rng.normal(0, rng.uniform(0.01, 0.08), (n, 3))
        elif kind == 3:
            p = np.round(rng.random((n, 3)) * 8) * 0.05
            p = np.concatenate([p, p[: n // 3]])
        else:
            p = np.round(rng.random((n, 3)) * 30) * 0.025
            p[:, 2] = 0.3
        eps = float(rng.choice([0.1, 0.05, 0.075, 0.125, rng.uniform(0.02, 0.2)]))
        yield p, eps, int(rng.integers(0, 16))


@pytest.mark.parametrize("max_components", [dbscan.MAX_MERGE_COMPONENTS, 0, 10**9],
                         ids=["default", "always-pairs", "never-pairs"])
def test_the_labels_are_open3ds(monkeypatch, max_components):
    monkeypatch.setattr(dbscan, "MAX_MERGE_COMPONENTS", max_components)
    for p, eps, min_points in clouds(seed=max_components % 7, count=150):
        np.testing.assert_array_equal(dbscan_labels(p, eps, min_points), open3d_labels(p, eps, min_points),
                                      err_msg=f"{len(p)} points, eps {eps}, min_points {min_points}")


def test_both_paths_are_taken(monkeypatch):
    """The cases above reach the k-nearest merge and the pair fallback (else the parametrisation tests less)."""
    taken = {"merge": 0, "pairs": 0}
    merge, pairs = dbscan._merge_touching, dbscan._labels_from_pairs

    def count_merge(pts, comp, k, eps):
        taken["merge"] += k > 1
        return merge(pts, comp, k, eps)

    def count_pairs(*a):
        taken["pairs"] += 1
        return pairs(*a)

    monkeypatch.setattr(dbscan, "_merge_touching", count_merge)
    monkeypatch.setattr(dbscan, "_labels_from_pairs", count_pairs)
    for p, eps, min_points in clouds(seed=0, count=150):
        dbscan_labels(p, eps, min_points)
    assert taken["merge"] > 10 and taken["pairs"] > 10


def test_the_radius_is_strict_and_a_border_point_takes_the_first_cluster():
    # two rows of 4 points 0.1 apart, 0.56 apart from each other; at eps 0.3 and min_points 4 the point between
    # them is within eps of an end of each row and is not core itself: it joins the row open3d meets first
    a = np.array([[0.0, 0, 0], [0.1, 0, 0], [0.2, 0, 0], [0.3, 0, 0]])
    b = a + [0.86, 0, 0]
    mid = np.array([[0.58, 0, 0]])
    pts = np.concatenate([b, mid, a])
    lab = dbscan_labels(pts, 0.3, 4)
    np.testing.assert_array_equal(lab, open3d_labels(pts, 0.3, 4))
    assert lab[:4].tolist() == [0] * 4 and lab[5:].tolist() == [1] * 4 and lab[4] == 0
    pair = np.array([[0.0, 0, 0], [0.5, 0, 0]])  # squared distance 0.25 == eps * eps: not neighbours
    assert dbscan_labels(pair, 0.5, 2).tolist() == open3d_labels(pair, 0.5, 2).tolist() == [-1, -1]
    assert dbscan_labels(pair, 0.5000001, 2).tolist() == [0, 0]


def test_empty_and_too_few_points():
    assert dbscan_labels(np.zeros((0, 3)), 0.1, 10).shape == (0,)
    assert dbscan_labels(np.zeros((3, 3)), 0.1, 10).tolist() == [-1, -1, -1]
    assert dbscan_labels(np.zeros((3, 3)), 0.1, 3).tolist() == [0, 0, 0]


def test_largest_cluster_keeps_the_biggest_and_falls_back_to_the_input():
    rng = np.random.default_rng(3)
    big = rng.normal(0, 0.02, (60, 3))
    small = rng.normal(0, 0.02, (20, 3)) + 2.0
    pts = np.concatenate([small, big])
    np.testing.assert_array_equal(largest_cluster(pts, 0.1, 10), big)
    scattered = rng.random((30, 3)) * 10  # every point noise: the cloud is kept as it was
    np.testing.assert_array_equal(largest_cluster(scattered, 0.1, 10), scattered)
