"""The static baselines, ConceptGraphs and DELTA, on synthetic percepts (no simulator).

Detections are built by hand: surface points of boxes on a 2.5 cm grid (perception's voxel), features = the real
MiniLM embedding of "a photo of a {label}" (loaded once per module), masks None (cached exploration percepts may
have none), pixel counts large enough for the filters unless a test says otherwise.
"""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest
import synthetic

from hitmem_cli.errors import HitmemError
from hitmem_cli.methods.conceptgraphs import ConceptGraphs, ConceptGraphsConfig, ConceptGraphsLive
from hitmem_cli.methods.delta import Delta
from hitmem_cli.perception.embeddings import get_encoder, label_text
from hitmem_cli.perception.types import Detection, Percept

ROOT = Path(__file__).resolve().parents[1]
REQUIRED_RECORD = {"attempts", "found", "relocation_started", "relocation_found"}
REQUIRED_ATTEMPT = {"stage", "kind", "label", "node_id", "found"}


@pytest.fixture(scope="module")
def enc():
    return get_encoder()


def emb(enc, label: str, noise: float = 0.0, seed: int = 0) -> np.ndarray:
    v = np.array(enc.encode([label_text(label)])[0], np.float64)
    if noise:
        v = v + noise * np.random.default_rng(seed).normal(size=v.shape) / np.sqrt(v.size)
    return (v / np.linalg.norm(v)).astype(np.float32)


def box(lo, hi, step=0.025, faces=("top", "xmin", "xmax", "ymin", "ymax")) -> np.ndarray:
    """Surface points of an axis-aligned box (a subset of its faces)."""
    return synthetic.box(lo, hi, step, faces)


def table(cx=0.0, cy=0.0, w=1.0, d=0.6, h=0.7) -> np.ndarray:
    return box((cx - w / 2, cy - d / 2, 0.0), (cx + w / 2, cy + d / 2, h))


def cup(cx, cy, z=0.7, s=0.1, faces=("top", "xmin", "xmax", "ymin", "ymax")) -> np.ndarray:
    return box((cx - s / 2, cy - s / 2, z), (cx + s / 2, cy + s / 2, z + s), faces=faces)


def det(points, feature, label, pixels=500, tick=0) -> Detection:
    pts = np.asarray(points, dtype=np.float64)
    return Detection(label=label, score=1.0, mask=None, bbox=(0, 0, 10, 10), points=pts, centroid=pts.mean(axis=0),
                     embedding=np.asarray(feature, np.float32), pixels=pixels, distance_m=1.0, tick=tick)


def percept(tick, dets=()) -> Percept:
    return Percept(tick=tick, cam_pos=np.array([0.0, -3.0, 1.5]), cam_rot=np.eye(3), detections=tuple(dets),
                   agents=())


def see(method, enc, tick, things=(), phase="explore"):
    """things: (label, points) or (label, points, feature)."""
    dets = [det(t[1], t[2] if len(t) > 2 else emb(enc, t[0]), t[0], tick=tick) for t in things]
    method.observe(percept(tick, dets), phase)


def drain(search, found_at=None):
    """Drive a search as the controller does, reporting absent everywhere (or found at node ``found_at``)."""
    out = []
    for _ in range(20):
        c = search.next()
        if c is None:
            break
        out.append(c)
        search.report(c, c.node_id == found_at)
    return out


# ---------------------------------------------------------------- ConceptGraphs


def by_label(cg, label):
    return [o for o in cg.objects if o.label == label]


def test_cg_two_views_of_one_object_associate(enc):
    cg = ConceptGraphs(enc)
    see(cg, enc, 1, [("Cup", cup(0, 0, faces=("top", "xmin", "ymin")))])
    view2 = cg.detection_object(det(cup(0, 0, faces=("top", "xmax", "ymax")), emb(enc, "Cup", 0.05), "Cup"), 2)
    spatial, visual = cg.similarities([view2])
    assert spatial[0, 0] + visual[0, 0] >= cg.config.sim_threshold
    assert 0.2 < spatial[0, 0] < 1.0 and visual[0, 0] > 0.99
    see(cg, enc, 2, [("Cup", cup(0, 0, faces=("top", "xmax", "ymax")), emb(enc, "Cup", 0.05))])
    assert len(cg.objects) == 1
    o = cg.objects[0]
    assert o.n_detections == 2 and o.label == "Cup"
    # the merged cloud covers both views (concatenated, re-voxelised) and the box is the whole cup
    assert np.allclose(o.bbox_min, [-0.05, -0.05, 0.7], atol=0.02) and np.allclose(o.bbox_max, [0.05, 0.05, 0.8],
                                                                                    atol=0.02)
    # count-weighted mean feature, re-normalised
    want = emb(enc, "Cup").astype(np.float64) + emb(enc, "Cup", 0.05).astype(np.float64)
    assert o.feature == pytest.approx(want / np.linalg.norm(want), abs=1e-6)


def test_cg_different_label_beside_stays_separate(enc):
    cg = ConceptGraphsLive(enc)
    see(cg, enc, 1, [("Cup", cup(0, 0))])
    apple = det(cup(0.1, 0, s=0.1), emb(enc, "Apple"), "Apple")  # touching the cup: the boxes meet
    spatial, visual = cg.similarities([cg.detection_object(apple, 2)])
    assert spatial[0, 0] > 0 and spatial[0, 0] + visual[0, 0] < cg.config.sim_threshold
    cg.observe(percept(2, [apple]), "execute")
    assert sorted(o.label for o in cg.objects) == ["Apple", "Cup"]
    # the same label well apart (no box contact) is a second object too: visual alone is ~1 < 1.2
    see(cg, enc, 3, [("Cup", cup(1.0, 0))])
    assert len(by_label(cg, "Cup")) == 2


def test_cg_detection_filters(enc):
    cg = ConceptGraphs(enc)
    few = cup(0, 0, s=0.05, faces=("top",))  # 9 points
    assert len(few) < 16
    see(cg, enc, 1, [("Cup", few)])
    cg.observe(percept(2, [det(cup(0, 0), emb(enc, "Cup"), "Cup", pixels=20)]), "explore")  # mask < 25 px
    assert cg.objects == [] and cg.counts["dropped_points"] == 1 and cg.counts["dropped_mask_area"] == 1
    # DBSCAN keeps the largest cluster: stray points far from the object are dropped
    stray = np.array([[2.0, 2.0, 2.0], [2.0, 2.03, 2.0], [-2.0, 0.0, 0.1]])
    see(cg, enc, 3, [("Cup", np.concatenate([cup(0, 0), stray]))])
    assert len(cg.objects) == 1 and cg.objects[0].bbox_max[0] < 0.1


def test_cg_objects_seen_under_three_times_are_not_returned(enc):
    cg = ConceptGraphs(enc)
    for t in (1, 2):
        see(cg, enc, t, [("Cup", cup(0, 0))])
    assert len(cg.objects) == 1 and cg.objects[0].n_detections == 2
    assert cg.search("Cup").next() is None
    assert cg.stats()["memory_objects_queryable"] == 0
    see(cg, enc, 3, [("Cup", cup(0, 0))])
    c = cg.search("Cup").next()
    assert c is not None and c.node_id == cg.objects[0].id and c.stage == "semantic" and c.kind == "object"
    assert c.sim == pytest.approx(1.0, abs=1e-4) and np.allclose(c.position, cg.objects[0].centroid)


def test_cg_keeps_a_ghost_after_a_move(enc):
    cg = ConceptGraphsLive(enc)  # even mapping every execution frame: the moved object is a second one
    tick = 0
    for _ in range(3):  # the cup on the table at A, seen 3 times
        tick += 1
        see(cg, enc, tick, [("DiningTable", table()), ("Cup", cup(-0.3, 0))])
    ghost = by_label(cg, "Cup")[0]
    for _ in range(3):  # moved 1 m to B (its embedding draws a little noise: a slightly lower cosine)
        tick += 1
        see(cg, enc, tick, [("CounterTop", table(cx=0.7, cy=1.2)), ("Cup", cup(0.7, 1.0), emb(enc, "Cup", 0.1, tick))],
            phase="execute")
    for _ in range(60):  # A seen empty, many times (3 rounds of denoising and merging)
        tick += 1
        see(cg, enc, tick, [("DiningTable", table())], phase="execute")
    cups = by_label(cg, "Cup")
    assert len(cups) == 2 and ghost in cups and ghost.n_detections == 3
    assert np.allclose(ghost.centroid[:2], [-0.3, 0.0], atol=0.02)  # still at A
    fresh = next(o for o in cups if o is not ghost)
    q = emb(enc, "Cup").astype(np.float64)
    assert float(ghost.feature @ q) > float(fresh.feature @ q) >= cg.config.min_sim
    s = cg.search("Cup")
    tried = drain(s)
    # by cosine: the ghost first (it is the better match), then the fresh one; each once; then nothing
    assert [c.node_id for c in tried] == [ghost.id, fresh.id]
    assert tried[0].score >= tried[1].score
    assert ghost in cg.objects  # reported absent, still in the map
    rec = s.record()
    assert REQUIRED_RECORD <= set(rec) and not rec["found"] and not rec["relocation_started"]
    assert all(REQUIRED_ATTEMPT <= set(a) for a in rec["attempts"])
    assert [a["found"] for a in rec["attempts"]] == [False, False]
    # a new search goes back to the ghost first: the map never learned
    assert cg.search("Cup").next().node_id == ghost.id


def test_cg_periodic_merge_joins_overlapping_same_label_objects(enc):
    cg = ConceptGraphs(enc)
    slab = box((-0.06, -0.06, 0.475), (0.06, 0.06, 0.5))  # a partial view: the top 2.5 cm of a tall box
    whole = box((-0.06, -0.06, 0.0), (0.06, 0.06, 0.5))
    see(cg, enc, 1, [("Vase", slab)])
    see(cg, enc, 2, [("Vase", whole)])  # only ~15% of the whole box lies on the slab: spatial + visual < 1.2
    see(cg, enc, 3, [("Apple", slab + [0.06, 0.0, 0.0])])  # overlapping both, another label: its own object
    assert [o.label for o in cg.objects] == ["Vase", "Vase", "Apple"]
    small, big, apple = cg.objects
    ov = cg.overlap_matrix()
    assert ov[0, 1] > 0.7 and ov[1, 0] < 0.2 and ov[2, 0] > 0  # [i, j]: the share of i's points near j
    while cg.frames < 19:
        see(cg, enc, cg.frames + 1)
    assert len(cg.objects) == 3  # not yet: merging runs every 20 frames
    see(cg, enc, 20)
    assert [o.label for o in cg.objects] == ["Vase", "Apple"]  # the slab merged into the whole; not the apple
    assert cg.objects[0] is big and big.n_detections == 2 and cg.resolve(small.id) == big.id
    assert cg.stats()["objects_merged"] == 1 and apple in cg.objects


def test_cg_is_frozen_after_exploration_and_the_live_variant_maps_every_phase(enc):
    """The paper's static ConceptGraphs maps the pre-exploration only; conceptgraphs-live maps every frame."""
    static, live = ConceptGraphs(enc), ConceptGraphsLive(enc)
    assert (static.name, live.name) == ("conceptgraphs", "conceptgraphs-live")
    assert not static.config.map_during_execution and live.config.map_during_execution
    for cg in (static, live):
        see(cg, enc, 1, [("DiningTable", table())])
        for t, phase in ((2, "execute"), (3, "manipulate"), (4, "execute")):
            see(cg, enc, t, [("DiningTable", table()), ("Cup", cup(0, 0))], phase=phase)
    assert [o.label for o in static.objects] == ["DiningTable"] and static.frames == 1
    assert static.counts["frames_not_mapped"] == 3 and static.search("Cup").next() is None
    assert sorted(o.label for o in live.objects) == ["Cup", "DiningTable"] and live.frames == 4
    assert ConceptGraphsLive(enc, {"map_during_execution": False}).config.map_during_execution is False


def test_cg_answers_carrier_and_lookalike_queries(enc):
    cg = ConceptGraphs(enc)
    for t in (1, 2, 3):
        see(cg, enc, t, [("DiningTable", table()), ("Cup", cup(0, 0))])
    c = cg.search("DiningTable", kind="carrier").next()
    assert c.kind == "carrier" and c.label == "DiningTable"
    # feature-based: a Mug query finds the cup (cos 0.81 >= min_sim), unlike DELTA's exact labels
    m = cg.search("Mug").next()
    assert m.label == "Cup" and cg.config.min_sim <= m.sim < 0.9
    assert cg.search("Apple").next() is None  # unrelated labels never pass the floor
    assert cg.stats()["memory_nodes"] == 2 and cg.stats()["frames"] == 3


# ---------------------------------------------------------------- DELTA


def kitchen(enc, d: Delta):
    """Explore frames: a table with a cup on it, a shelf elsewhere, a cup on the floor."""
    for t in range(1, 4):
        see(d, enc, t, [("DiningTable", table()), ("Cup", cup(0.2, 0.0)), ("Shelf", table(cx=3.0, w=0.9, d=0.35,
                                                                                          h=1.6)),
                        ("Cup", cup(1.5, 1.5, z=0.0))])


def test_delta_ignores_everything_after_exploration(enc):
    d = Delta(enc)
    kitchen(enc, d)
    n = len(d.instances)
    see(d, enc, 10, [("Apple", cup(0.0, 0.0))], phase="execute")
    see(d, enc, 11, [("Mug", cup(2.0, -1.0))], phase="manipulate")
    assert len(d.instances) == n and d.search("Apple").next() is None and d.search("Mug").next() is None
    st = d.stats()
    assert st["frames_ignored"] == 2 and st["frames_used"] == 3 and st["memory_nodes"] == 4


def test_delta_parent_rule(enc):
    d = Delta(enc)
    kitchen(enc, d)
    graph = {g["id"]: g for g in d.scene_graph()}
    on_table = next(g for g in graph.values() if g["class"] == "Cup" and g["location"][0] < 1)
    on_floor = next(g for g in graph.values() if g["class"] == "Cup" and g["location"][0] > 1)
    assert on_table["parent_class"] == "DiningTable" and on_floor["parent"] is None
    assert graph[on_table["parent"]]["parent"] is None  # carriers have no parent
    assert on_table["affordances"] == {"pickupable": True, "openable": False, "receptacle": "basin"}
    # a book on a middle board of the shelf sits inside its box: "in" the shelf (gap 0)
    see(d, enc, 5, [("Book", cup(3.0, 0.0, z=0.8, s=0.12))])
    book = next(g for g in d.scene_graph() if g["class"] == "Book")
    assert book["parent_class"] == "Shelf"


def test_delta_plan_next_instance_then_none_and_source_pruning(enc):
    d = Delta(enc)
    kitchen(enc, d)
    cups = sorted(i.id for i in d.instances if i.cls == "Cup")
    assert len(cups) == 2
    s = d.search("Cup")
    tried = drain(s)
    assert [c.node_id for c in tried] == cups and s.next() is None  # by id; after both absent: nothing
    assert all(c.stage == "semantic" and c.kind == "object" for c in tried)
    rec = s.record()
    assert REQUIRED_RECORD <= set(rec) and all(REQUIRED_ATTEMPT <= set(a) for a in rec["attempts"])
    # the instruction's carrier prunes the graph to the cups on a DiningTable
    on_table = next(i.id for i in d.instances if i.cls == "Cup" and i.location[0] < 1)
    s = d.search("Cup", source="DiningTable")
    assert [c.node_id for c in drain(s)] == [on_table] and s.record()["source_pruned"]
    # a carrier with no cup on it: the pruning is dropped
    assert [c.node_id for c in drain(d.search("Cup", source="Shelf"))] == cups
    # found ends the search
    s = d.search("Cup")
    assert [c.node_id for c in drain(s, found_at=cups[0])] == cups[:1] and s.record()["found"]
    # carriers by label
    c = d.search("DiningTable", kind="carrier").next()
    assert c.kind == "carrier" and c.label == "DiningTable"
    assert d.search("CounterTop", kind="carrier").next() is None


def test_delta_label_match_is_exact_and_class_is_the_majority(enc):
    d = Delta(enc)
    for t in range(1, 6):  # a cup perceived as a mug in one frame of five: one instance, class Cup
        see(d, enc, t, [("Mug" if t == 3 else "Cup", cup(0, 0, faces=("top", "xmin") if t % 2 else ("top", "xmax")))])
    assert len(d.instances) == 1
    inst = d.instances[0]
    assert inst.cls == "Cup" and inst.labels == {"Cup": 4, "Mug": 1}
    assert d.search("Mug").next() is None  # exact labels: no Mug in the graph
    assert d.search("Cup").next().node_id == inst.id
    # two cups 1 m apart stay two instances; a real mug beside the cup is its own instance
    see(d, enc, 6, [("Cup", cup(1.0, 0)), ("Mug", cup(0.0, 0.2))])
    assert sorted(i.cls for i in d.instances) == ["Cup", "Cup", "Mug"]
    assert [c.label for c in drain(d.search("Mug"))] == ["Mug"]


# ---------------------------------------------------------------- both


@pytest.mark.parametrize("cls", [ConceptGraphs, Delta])
def test_carrier_search_orders_equal_matches_by_the_named_landmark(enc, cls):
    m = cls(enc)
    for t in range(1, 4):  # two side tables; the floor lamp stands by the second one
        see(m, enc, t, [("SideTable", table(cx=0.0, w=0.5, d=0.5, h=0.6)), ("SideTable", table(cx=3.0, w=0.5, d=0.5,
                                                                                               h=0.6)),
                        ("FloorLamp", table(cx=3.6, w=0.3, d=0.3, h=1.5))])
    ids = [c.node_id for c in drain(m.search("SideTable", kind="carrier"))]
    near = [c.node_id for c in drain(m.search("SideTable", kind="carrier", near="FloorLamp"))]
    assert len(ids) == 2 and near == ids[::-1]  # by id / by cosine, then nearest the lamp first
    off = cls(enc, {"use_near": False})
    for t in range(1, 4):
        see(off, enc, t, [("SideTable", table(cx=0.0, w=0.5, d=0.5, h=0.6)), ("SideTable", table(cx=3.0, w=0.5,
                                                                                                 d=0.5, h=0.6)),
                          ("FloorLamp", table(cx=3.6, w=0.3, d=0.3, h=1.5))])
    assert [c.node_id for c in drain(off.search("SideTable", kind="carrier", near="FloorLamp"))] == ids
    # object searches ignore the landmark
    assert m.search("FloorLamp", near="SideTable").next().label == "FloorLamp"



@pytest.mark.parametrize("cls", [ConceptGraphs, Delta])
def test_unknown_or_bad_params_are_rejected(enc, cls):
    with pytest.raises(HitmemError, match=rf"--set: unknown parameter 'x' for {cls.name} \(known: "):
        cls(enc, {"x": 1})
    key = "sim_threshold" if cls is ConceptGraphs else "fuse_gap_m"
    with pytest.raises(HitmemError, match=key):
        cls(enc, {key: "high"})
    assert cls(enc, {key: 0.9}).config.__getattribute__(key) == 0.9


def test_cg_params_types():
    enc = None  # the constructor does not need the encoder
    cg = ConceptGraphs(enc, {"obj_min_detections": 2, "denoise_interval": 5.0, "dbscan_remove_noise": False})
    assert cg.config == ConceptGraphsConfig(obj_min_detections=2, denoise_interval=5, dbscan_remove_noise=False)
    with pytest.raises(HitmemError, match="obj_min_detections"):
        ConceptGraphs(enc, {"obj_min_detections": 2.5})
    with pytest.raises(HitmemError, match="obj_min_detections"):
        ConceptGraphs(enc, {"obj_min_detections": 0})


def _imported(path: Path, package: str) -> list[str]:
    """Absolute names of everything a file imports (relative imports resolved), importlib calls included."""
    out: list[str] = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            out += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")[: len(package.split(".")) - (node.level - 1)] if node.level else []
            mod = ".".join(base + ([node.module] if node.module else []))
            out += [mod] + [f"{mod}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            fn = node.func
            if (fn.attr if isinstance(fn, ast.Attribute) else getattr(fn, "id", "")) in ("import_module",
                                                                                          "__import__"):
                out.append(str(node.args[0].value))
    return out


@pytest.mark.parametrize("name", ["conceptgraphs.py", "delta.py"])
def test_baselines_never_import_sim(name):
    mods = _imported(ROOT / "hitmem_cli" / "methods" / name, "hitmem_cli.methods")
    assert "hitmem_cli.memory.fusion" in mods or "hitmem_cli.methods.base" in mods  # the checker sees imports
    assert not [m for m in mods if m == "hitmem_cli.sim" or m.startswith("hitmem_cli.sim.")]


def test_registry_names_match():
    assert ConceptGraphs.name == "conceptgraphs" and Delta.name == "delta"
