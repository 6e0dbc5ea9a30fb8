"""Perception: detections from real rendered frames, the noise model, the no-sim-id boundary, the text encoder."""

from __future__ import annotations

import ast
import dataclasses
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hitmem_cli.perception import (
    CARRIER_PROMPT,
    THETA_SEM,
    AgentSighting,
    Detection,
    Frame,
    NoiseConfig,
    Observer,
    Percept,
    class_affinity_prompt,
    get_encoder,
    label_text,
)
from hitmem_cli.perception import embeddings as emb_mod
from hitmem_cli.perception import observer as obs_mod
from hitmem_cli.vocabulary import CATEGORIES

PERCEPTION = Path(__file__).resolve().parent.parent / "hitmem_cli" / "perception"


# ---- fixtures --------------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def encoder():
    enc = get_encoder()
    enc.encode([CARRIER_PROMPT])  # load once for the module (a few seconds)
    return enc


@pytest.fixture(scope="module")
def env(tiny_scene):
    from hitmem_cli.sim.env import DynaEnv

    e = DynaEnv(tiny_scene)
    yield e
    e.close()


@pytest.fixture(scope="module")
def table_view(env):
    """The ego looking at the dining table with the bowl and the apple in it (and the ground truth)."""
    from hitmem_cli.sim.actions import Action

    env.reset()
    obs, *_ = env.step(Action("GoToPosition", position=(1.75, 0.5), heading_deg=90, horizon_deg=30))
    truth = {o: (env.world.position(o), *env.rules.object_aabb(o)) for o in ("bowl_1", "apple_1", "table_1")}
    return Frame.from_observation(obs), truth


@pytest.fixture(scope="module")
def human_view(env):
    """The ego at (0.5, 0.5) facing +x, the human 1.5 m in front of it, facing the ego."""
    obs, _ = env.reset(options={"ego_pose": (0.5, 0.5, 0, 0.0), "human_pose": (2.0, 0.5, 180)})
    st = env.world.agents["human"]
    truth = np.array([*env.scene.grid.center(*st.cell), 0.0])
    return Frame.from_observation(obs), truth


def synthetic_frame(instances, *, size=100, background_depth=0.0, tick=3):
    """A camera at the origin looking down -z (world = camera frame); instances: (label, (u0, v0, u1, v1), depth)."""
    depth = np.full((size, size), background_depth, np.float32)
    seg = np.full((size, size), -1, np.int32)
    labels = []
    for k, (label, (u0, v0, u1, v1), d) in enumerate(instances):
        seg[v0:v1, u0:u1] = k
        depth[v0:v1, u0:u1] = d
        labels.append(label)
    f = size / 2.0
    K = np.array([[f, 0, size / 2], [0, f, size / 2], [0, 0, 1.0]])
    return Frame(None, depth, seg, tuple(labels), K, np.zeros(3), np.eye(3), tick)


def assert_same_points(a: np.ndarray, b: np.ndarray, atol: float = 1e-6) -> None:
    """Equal as point sets (order-free), to atol."""
    from scipy.spatial import cKDTree

    assert a.shape == b.shape
    assert cKDTree(b).query(a)[0].max() <= atol and cKDTree(a).query(b)[0].max() <= atol


def by_label(percept: Percept) -> dict[str, Detection]:
    out: dict[str, Detection] = {}
    for d in percept.detections:
        assert d.label not in out, f"{d.label} detected twice"
        out[d.label] = d
    return out


# ---- real frames, perfect perception ---------------------------------------------------------------------------

def test_table_view_detects_bowl_apple_and_table_in_world_frame(table_view, encoder):
    frame, truth = table_view
    dets = by_label(Observer(NoiseConfig.none(), encoder=encoder).observe(frame))
    assert {"Bowl", "Apple", "DiningTable"} <= set(dets)
    assert not {"Wall", "Floor", "Ceiling", "Robot", "Human"} & set(dets)
    for label, oid in (("Bowl", "bowl_1"), ("Apple", "apple_1")):
        d = dets[label]
        origin, lo, hi = truth[oid]
        pts = d.points
        assert pts.ndim == 2 and pts.shape[1] == 3 and len(pts) >= 16
        # world frame: every point inside the object's box (1.5 cm slack for voxel averaging)
        assert np.all(pts >= lo - 0.015) and np.all(pts <= hi + 0.015), label
        # the origin is the bottom centre: compare xy with the points' box centre, z with the object's height range
        box_xy = (pts[:, :2].min(0) + pts[:, :2].max(0)) / 2
        assert np.linalg.norm(box_xy - origin[:2]) < 0.03, (label, box_xy, origin)
        assert np.linalg.norm(d.centroid - (lo + hi) / 2) < 0.03, (label, d.centroid, (lo + hi) / 2)
        assert origin[2] - 0.01 <= pts[:, 2].min() and pts[:, 2].max() <= hi[2] + 0.01
        np.testing.assert_allclose(d.centroid, pts.mean(0))
    table = dets["DiningTable"]
    _, lo, hi = truth["table_1"]
    assert np.all(table.points >= lo - 0.015) and np.all(table.points <= hi + 0.015)
    assert table.points[:, 2].max() > hi[2] - 0.02  # the top surface is seen
    # the bowl's mask is where the bowl is in the image, the box is the mask's box
    bowl = dets["Bowl"]
    v, u = np.nonzero(bowl.mask)
    assert bowl.bbox == (u.min(), v.min(), u.max() + 1, v.max() + 1) and bowl.pixels == bowl.mask.sum()
    assert 0.8 < bowl.distance_m < 2.0 and bowl.score == 1.0 and bowl.tick == frame.tick


def test_human_in_view_becomes_a_sighting_at_its_ground_point(human_view, encoder):
    frame, truth = human_view
    assert "Human" in frame.labels
    percept = Observer(NoiseConfig.none(), encoder=encoder).observe(frame)
    assert len(percept.agents) == 1 and all(d.label != "Human" for d in percept.detections)
    s = percept.agents[0]
    assert isinstance(s, AgentSighting) and s.tick == frame.tick
    assert np.linalg.norm(s.position[:2] - truth[:2]) < 0.1, (s.position, truth)
    assert s.position[2] == pytest.approx(0.0)


def test_no_human_no_sighting(table_view, encoder):
    frame, _ = table_view
    assert Observer(NoiseConfig.none(), encoder=encoder).observe(frame).agents == ()


# ---- the no-sim-id boundary ------------------------------------------------------------------------------------

def test_detections_carry_no_simulator_ids(table_view, encoder):
    frame, _ = table_view
    names = {f.name for f in dataclasses.fields(Detection)}
    assert names == {"label", "score", "mask", "bbox", "points", "centroid", "embedding", "pixels", "distance_m",
                     "tick", "raw_points"}
    assert not any("id" in n.split("_") or "index" in n or "instance" in n for n in names)
    for d in Observer(NoiseConfig.none(), encoder=encoder).observe(frame).detections:
        assert d.mask.dtype == bool and d.mask.shape == frame.depth.shape
        assert isinstance(d.label, str) and d.label in CATEGORIES
        assert d.points.dtype == np.float64 and d.embedding.dtype == np.float32
        assert isinstance(d.pixels, int) and isinstance(d.tick, int)
        assert isinstance(d.raw_points, int) and len(d.points) <= d.raw_points == d.raw_count <= d.pixels


def test_percept_does_not_depend_on_instance_numbering(table_view, encoder):
    """Relabel the segmentation's instance indices: the percept must not change (it carries no index)."""
    frame, _ = table_view
    n = len(frame.labels)
    perm = np.random.default_rng(3).permutation(n)  # old index k -> new index perm[k]
    seg = np.where(frame.seg >= 0, perm[np.maximum(frame.seg, 0)], -1).astype(np.int32)
    labels = [""] * n
    for k, lab in enumerate(frame.labels):
        labels[perm[k]] = lab
    shuffled = dataclasses.replace(frame, seg=seg, labels=tuple(labels))
    a = by_label(Observer(NoiseConfig.none(), encoder=encoder).observe(frame))
    b = by_label(Observer(NoiseConfig.none(), encoder=encoder).observe(shuffled))
    assert a.keys() == b.keys()
    for k in a:
        assert_same_points(a[k].points, b[k].points, atol=1e-9)
        assert (a[k].mask == b[k].mask).all() and a[k].bbox == b[k].bbox


def test_perception_imports_only_the_vocabulary():
    for path in PERCEPTION.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            mods = []
            if isinstance(node, ast.ImportFrom) and node.module:
                mods = [("." * node.level) + node.module]
            elif isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            for m in mods:
                if "sim" in m.split(".") or m.startswith("hitmem_cli.") and not m.startswith("hitmem_cli.perception"):
                    assert m == "hitmem_cli.vocabulary", f"{path.name} imports {m}"
    code = ("import sys, hitmem_cli.perception\n"
            "heavy = [m for m in ('mujoco', 'torch', 'sentence_transformers', 'hitmem_cli.sim') if m in sys.modules]\n"
            "assert not heavy, heavy")  # the encoder loads on first use, never at import
    subprocess.run([sys.executable, "-c", code], check=True)


# ---- noise -----------------------------------------------------------------------------------------------------

def _summary(p: Percept):
    return [(d.label, d.points, d.embedding, d.score) for d in p.detections], [a.position for a in p.agents]


def test_default_noise_is_deterministic_per_seed_and_differs_across_seeds(table_view, encoder):
    frame, _ = table_view
    runs = [Observer(encoder=encoder, rng=np.random.default_rng(s)).observe(frame) for s in (7, 7, 8)]
    (da, _), (db, _), (dc, _) = map(_summary, runs)
    assert [x[0] for x in da] == [x[0] for x in db]
    for x, y in zip(da, db, strict=True):
        np.testing.assert_array_equal(x[1], y[1])
        np.testing.assert_array_equal(x[2], y[2])
    same = len(da) == len(dc) and all(
        x[0] == y[0] and x[1].shape == y[1].shape and np.array_equal(x[1], y[1]) for x, y in zip(da, dc, strict=True))
    assert not same
    assert any(d.label in ("DiningTable", "Bowl") for d in runs[0].detections)


def test_a_stream_of_frames_replays_identically_for_a_seed(table_view, human_view, encoder):
    stream = [table_view[0], human_view[0], table_view[0]]
    cfg = dataclasses.replace(NoiseConfig.default(), agent_pos_sigma=0.02, agent_dropout=0.3)
    a = [_summary(p) for p in map(Observer(cfg, encoder=encoder, rng=np.random.default_rng(11)).observe, stream)]
    b = [_summary(p) for p in map(Observer(cfg, encoder=encoder, rng=np.random.default_rng(11)).observe, stream)]
    for (da, sa), (db, sb) in zip(a, b, strict=True):
        assert [x[0] for x in da] == [x[0] for x in db] and len(sa) == len(sb)
        for x, y in zip(da, db, strict=True):
            np.testing.assert_array_equal(x[1], y[1])
        for x, y in zip(sa, sb, strict=True):
            np.testing.assert_array_equal(x, y)
    # the same frame seen again later is perceived afresh (new noise draws), not replayed
    assert not np.array_equal(a[0][0][0][1], a[2][0][0][1])


def test_confusion_probability_one_turns_cup_into_mug(table_view, encoder):
    frame, _ = table_view
    cup_frame = dataclasses.replace(frame, labels=tuple("Cup" if lab == "Bowl" else lab for lab in frame.labels))
    always = Observer(dataclasses.replace(NoiseConfig.none(), confusion_p=1.0), encoder=encoder,
                      rng=np.random.default_rng(0))
    labels = {d.label for d in always.observe(cup_frame).detections}
    assert "Mug" in labels and "Cup" not in labels
    assert "DiningTable" in labels  # no look-alike: never confused
    assert "Tomato" in labels and "Apple" not in labels  # Apple's look-alike
    never = Observer(NoiseConfig.none(), encoder=encoder)
    assert "Cup" in {d.label for d in never.observe(cup_frame).detections}
    # at 0.5 both happen over a few frames
    half = Observer(dataclasses.replace(NoiseConfig.none(), confusion_p=0.5), encoder=encoder,
                    rng=np.random.default_rng(1))
    seen = {d.label for _ in range(20) for d in half.observe(cup_frame).detections}
    assert {"Cup", "Mug"} <= seen


def test_confused_embedding_is_the_look_alikes(table_view, encoder):
    frame, _ = table_view
    cfg = dataclasses.replace(NoiseConfig.none(), confusion_p=1.0)
    d = by_label(Observer(cfg, encoder=encoder).observe(frame))["Tomato"]
    np.testing.assert_allclose(d.embedding, encoder.encode([label_text("Tomato")])[0], atol=1e-6)


def test_masks_below_min_pixels_are_never_detected(encoder):
    frame = synthetic_frame([("Apple", (10, 10, 14, 16), 1.0),  # 24 px
                             ("Bowl", (40, 40, 45, 45), 1.0)])  # 25 px
    got = {d.label for d in Observer(NoiseConfig.none(), encoder=encoder, min_points=1).observe(frame).detections}
    assert got == {"Bowl"}
    cfg = NoiseConfig.default()
    for seed in range(30):
        dets = Observer(cfg, encoder=encoder, rng=np.random.default_rng(seed), min_points=1).observe(frame)
        assert all(d.label not in ("Apple", "Tomato") for d in dets.detections)
    assert cfg.detection_probability(24, 1.0, 10.0) == 0.0


def test_the_point_floor_counts_valid_raw_points_not_voxels(encoder):
    """ConceptGraphs' 16-point floor is on the back-projected points before downsampling: a 6 x 6 px watch
    0.25 m away (36 valid points in a few 2.5 cm voxels) is kept; 25 px of which only 10 have a depth are not."""
    frame = synthetic_frame([("Watch", (10, 10, 16, 16), 0.25)])
    (d,) = Observer(NoiseConfig.none(), encoder=encoder).observe(frame).detections
    assert d.raw_points == 36 and 3 <= len(d.points) < 16
    assert Observer(NoiseConfig.none(), encoder=encoder, min_voxels=len(d.points) + 1).observe(frame).detections == ()
    holes = synthetic_frame([("Watch", (10, 10, 15, 15), 0.25)])
    holes.depth[10:13, 10:15] = 0.0  # 15 of the 25 pixels without a depth
    assert Observer(NoiseConfig.none(), encoder=encoder).observe(holes).detections == ()
    loose = Observer(NoiseConfig.none(), encoder=encoder, min_points=10, min_voxels=1)
    assert len(loose.observe(holes).detections) == 1


def test_detection_probability_falls_with_size_distance_and_slenderness():
    cfg = NoiseConfig.default()
    p = cfg.detection_probability
    assert p(2000, 1.5, 20) > 0.99
    assert p(30, 1.5, 20) < p(60, 1.5, 20) < p(200, 1.5, 20)
    assert p(500, 5.5, 20) < p(500, 4.0, 20) < p(500, 2.0, 20)
    assert p(500, 1.5, 2.0) < 0.5 < p(500, 1.5, 6.0)
    assert NoiseConfig.none().detection_probability(25, 50.0, 0.1) == 1.0
    with pytest.raises(ValueError):
        NoiseConfig(confusion_p=1.5)
    with pytest.raises(ValueError):
        NoiseConfig(agent_dropout=-0.1)


def test_far_and_large_masks_are_dropped(encoder):
    far = synthetic_frame([("Box", (20, 20, 40, 40), 7.0)])
    assert Observer(NoiseConfig.none(), encoder=encoder, min_points=1).observe(far).detections == ()
    near = synthetic_frame([("Box", (20, 20, 40, 40), 5.5)])
    assert len(Observer(NoiseConfig.none(), encoder=encoder, min_points=1).observe(near).detections) == 1
    big = synthetic_frame([("Sofa", (0, 0, 100, 60), 2.0), ("Box", (20, 70, 40, 90), 2.0)])  # 60% of the image
    got = Observer(NoiseConfig.none(), encoder=encoder, min_points=1).observe(big).detections
    assert [d.label for d in got] == ["Box"]


def test_no_depth_noise_gives_exact_points(table_view, encoder):
    frame, _ = table_view
    K = frame.intrinsics
    rot, pos = np.asarray(frame.cam_rot), np.asarray(frame.cam_pos)

    def reference(mask):
        v, u = np.nonzero(mask & (frame.depth > 0) & (frame.depth <= 6.0))
        d = frame.depth[v, u].astype(np.float64)
        cam = np.stack([(u + 0.5 - K[0, 2]) * d / K[0, 0], -(v + 0.5 - K[1, 2]) * d / K[1, 1], -d], axis=1)
        return pos + cam @ rot.T

    # voxels far smaller than a pixel's footprint: every point is one back-projected pixel
    exact = by_label(Observer(NoiseConfig.none(), encoder=encoder, voxel_m=1e-4).observe(frame))
    for label in ("Bowl", "Apple", "DiningTable"):
        d = exact[label]
        ref = reference(d.mask)
        assert_same_points(d.points, ref)
    noisy = by_label(Observer(dataclasses.replace(NoiseConfig.none(), depth_sigma0=0.005), encoder=encoder,
                              voxel_m=1e-4).observe(frame))
    d = noisy["DiningTable"]
    assert np.abs(np.sort(d.points, axis=0) - np.sort(reference(d.mask), axis=0)).max() > 1e-3


def test_voxel_hashing_agrees_with_the_column_sort_fallback(table_view, encoder, monkeypatch):
    frame, _ = table_view
    a = by_label(Observer(NoiseConfig.none(), encoder=encoder).observe(frame))
    monkeypatch.setattr(obs_mod, "_KEY_LIMIT", 0)
    b = by_label(Observer(NoiseConfig.none(), encoder=encoder).observe(frame))
    assert a.keys() == b.keys()
    for k in a:
        assert_same_points(a[k].points, b[k].points, atol=1e-9)
    # voxel means are one per occupied 2.5 cm voxel
    t = a["DiningTable"].points
    assert len(np.unique(np.floor(t / 0.025), axis=0)) == len(t)


def test_agent_dropout_and_position_noise(human_view, encoder):
    frame, truth = human_view
    gone = Observer(dataclasses.replace(NoiseConfig.default(), agent_dropout=1.0), encoder=encoder)
    assert all(gone.observe(frame).agents == () for _ in range(5))
    clean = Observer(NoiseConfig.none(), encoder=encoder).observe(frame).agents[0].position
    noisy = Observer(dataclasses.replace(NoiseConfig.none(), agent_pos_sigma=0.02), encoder=encoder,
                     rng=np.random.default_rng(5))
    pos = np.array([noisy.observe(frame).agents[0].position for _ in range(40)])
    off = pos[:, :2] - clean[:2]
    assert 0.01 < off.std() < 0.03 and np.all(pos[:, 2] == clean[2])
    half = Observer(dataclasses.replace(NoiseConfig.none(), agent_dropout=0.3), encoder=encoder,
                    rng=np.random.default_rng(2))
    kept = sum(len(half.observe(frame).agents) for _ in range(100))
    assert 50 < kept < 90


# ---- embeddings ------------------------------------------------------------------------------------------------

def test_detection_embeddings_are_unit_label_vectors(table_view, encoder):
    frame, _ = table_view
    clean = by_label(Observer(NoiseConfig.none(), encoder=encoder).observe(frame))
    noisy = by_label(Observer(encoder=encoder, rng=np.random.default_rng(0)).observe(frame))
    for label, d in clean.items():
        ref = encoder.encode([label_text(label)])[0]
        assert d.embedding.shape == (encoder.dim,) and d.embedding.dtype == np.float32
        np.testing.assert_allclose(d.embedding, ref, atol=1e-6)
    for label, d in noisy.items():
        ref = encoder.encode([label_text(label)])[0]
        assert abs(np.linalg.norm(d.embedding) - 1) < 1e-5
        assert 0.995 < float(d.embedding @ ref) < 1.0


def test_encoder_unit_rows_and_cache(encoder):
    texts = ["a photo of a bowl", "a photo of a sink", "a photo of a bowl"]
    v = encoder.encode(texts)
    assert v.shape == (3, 384) and v.dtype == np.float32 and encoder.dim == 384
    np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0, atol=1e-5)
    np.testing.assert_array_equal(v[0], v[2])
    assert encoder.encode_one("a photo of a bowl") is encoder.encode_one("a photo of a bowl")
    assert get_encoder() is encoder
    model = encoder._model
    calls = []

    class Counting:
        def encode(self, *a, **k):
            calls.append(a)
            return model.encode(*a, **k)

    encoder._model = Counting()
    try:
        again = encoder.encode(texts)
        assert calls == []  # served from the cache: no model call
        encoder.encode(["a photo of a teapot on a windowsill"])
        assert len(calls) == 1
    finally:
        encoder._model = model
    np.testing.assert_array_equal(again, v)
    assert encoder.encode([]).shape == (0, 384)


def test_carrier_test_at_theta_sem_reaches_the_recorded_accuracy(encoder):
    r = emb_mod.carrier_accuracy(encoder)
    assert r["n"] == 74
    assert r["accuracy"] >= emb_mod.THETA_SEM_ACCURACY - 1e-9 >= 0.9
    assert emb_mod.carrier_accuracy(encoder, theta=THETA_SEM + 0.05)["accuracy"] < r["accuracy"]
    assert label_text("SaltShaker") == "a photo of a salt shaker"
    assert label_text("Fridge") == "a photo of a refrigerator"
    assert class_affinity_prompt("bowl") == "A receptacle where a bowl is most often placed"
    assert CARRIER_PROMPT == "furniture or appliances for holding objects"
    s = encoder.encode([class_affinity_prompt("bowl")])[0] @ encoder.encode([label_text("Sink"), label_text("Bed")]).T
    assert s[0] > s[1]
