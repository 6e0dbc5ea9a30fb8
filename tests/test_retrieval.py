"""HitMem's multi-modal context-aware retrieval (Algorithm 1) on hand-built memories (no simulator).

Memories are fed synthetic percepts: box-surface point clouds for furniture and small objects standing on them,
features = the real MiniLM embedding of "a photo of a {label}" (loaded once per module), external-agent sightings
for the trajectory. The scene area is fixed (10 m^2: eta = 1, lambda = 0.1 per tick).
"""

from __future__ import annotations

import ast
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import synthetic

from hitmem_cli.memory import HierarchicalMemory, MemoryConfig
from hitmem_cli.methods.retrieval import (
    HitMemSearch,
    RetrievalConfig,
    affinity_vector,
    class_affinity,
    displacement_vector,
    minmax,
    relocation_candidates,
    sector_mask,
    semantic_query,
    softmax,
)
from hitmem_cli.perception.embeddings import CARRIER_PROMPT, THETA_SEM, get_encoder, label_text
from hitmem_cli.perception.types import AgentSighting, Detection, Percept

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def enc():
    return get_encoder()


def emb(enc, label: str) -> np.ndarray:
    return enc.encode([label_text(label)])[0]


def new_memory(enc, **kw) -> HierarchicalMemory:
    # fov_deg=None: the synthetic percepts have no real camera, so no node point may be discounted as out of view
    return HierarchicalMemory(MemoryConfig(carrier_embedding=enc.encode([CARRIER_PROMPT])[0], theta_sem=THETA_SEM,
                                           fov_deg=None, scene_area_m2=10.0, **kw))


# ---------------------------------------------------------------- synthetic geometry and percepts


def box(lo, hi, step=0.05, faces=("top", "xmin", "xmax", "ymin", "ymax")) -> np.ndarray:
    """Surface points of an axis-aligned box (a subset of its faces)."""
    return synthetic.box(lo, hi, step, faces)


def furniture(cx, cy, w=0.8, d=0.6, h=0.6) -> np.ndarray:
    return box((cx - w / 2, cy - d / 2, 0.0), (cx + w / 2, cy + d / 2, h))


def item(cx, cy, z, s=0.12) -> np.ndarray:
    """A small object standing on height z (all faces but the hidden bottom)."""
    return box((cx - s / 2, cy - s / 2, z), (cx + s / 2, cy + s / 2, z + s), step=0.02)


def det(points, feature, label) -> Detection:
    pts = np.asarray(points, dtype=np.float64)
    return Detection(label=label, score=1.0, mask=np.zeros((2, 2), bool), bbox=(0, 0, 1, 1), points=pts,
                     centroid=pts.mean(axis=0), embedding=np.asarray(feature, np.float32), pixels=len(pts),
                     distance_m=1.0, tick=0)


def percept(tick, dets=(), agents=()) -> Percept:
    return Percept(tick=tick, cam_pos=np.array([0.0, -4.0, 1.5]), cam_rot=np.eye(3), detections=tuple(dets),
                   agents=tuple(AgentSighting(position=np.array([x, y, 0.0]), tick=t) for t, (x, y) in agents))


def see(mem, enc, tick, things=(), agents=()):
    """things: (label, points); returns the ids of the nodes created."""
    before = set(mem.nodes)
    mem.update(percept(tick, [det(p, emb(enc, lab), lab) for lab, p in things], agents))
    return sorted(set(mem.nodes) - before)


def by_label(mem, label):
    return [n for n in mem if n.label == label]


def walk(points, t0, step=0.25):
    """Sightings every ``step`` m along a polyline, one tick each, from tick t0."""
    out, t = [], t0
    for (x0, y0), (x1, y1) in zip(points[:-1], points[1:], strict=True):
        n = max(1, round(math.hypot(x1 - x0, y1 - y0) / step))
        for i in range(n):
            out.append((t, (x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n)))
            t += 1
    out.append((t, points[-1]))
    return out


# ---------------------------------------------------------------- scenes


def living_room(enc):
    """DiningTable at the origin with a Book, an Apple and a Cup on it (tick 1); Shelf east, Fridge north-east,
    Sofa west; a human walks from the west to the book and then east (ticks 10-30)."""
    mem = new_memory(enc)
    see(mem, enc, 1, [("DiningTable", furniture(0, 0, 1.2, 0.8, 0.75)), ("Book", item(0.2, 0.0, 0.75)),
                      ("Apple", item(-0.3, 0.1, 0.75)), ("Cup", item(-0.2, -0.2, 0.75)),
                      ("Shelf", furniture(3.0, 0.0, 0.9, 0.35, 1.2)), ("Fridge", furniture(2.2, 2.4, 0.75, 0.7, 1.8)),
                      ("Sofa", furniture(-3.0, 0.0, 2.0, 0.9, 0.45))])
    see(mem, enc, 30, agents=walk([(-2.0, -1.0), (0.2, -0.6), (2.0, -0.6)], 10))
    return mem


def test_scene_is_built_as_intended(enc):
    mem = living_room(enc)
    labels = {n.label: n for n in mem}
    assert {c.label for c in mem.carriers()} == {"DiningTable", "Shelf", "Fridge", "Sofa"}
    table = labels["DiningTable"]
    assert {k.label for k in mem.children(table.id)} == {"Book", "Apple", "Cup"}
    assert len(mem.trajectory_arrays()[0]) > 10 and mem.now == 30


# ---------------------------------------------------------------- min-max and the semantic query


def test_minmax_details():
    assert np.allclose(minmax([1.0, 3.0, 2.0]), [0.0, 1.0, 0.5])
    assert np.allclose(minmax([0.4, 0.4]), [1.0, 1.0])  # constant > 0: all 1
    assert np.allclose(minmax([0.7]), [1.0])  # a single node is "the best"
    assert np.allclose(minmax([0.0, 0.0]), [0.0, 0.0])  # constant 0 (e.g. underflowed activeness): all 0
    assert minmax([]).shape == (0,)


def test_target_node_outranks_others_and_score_is_the_formula(enc):
    mem = living_room(enc)
    book = by_label(mem, "Book")[0]
    out = semantic_query(mem, emb(enc, "Book"))
    assert [c.node_id for c in out] == [book.id]  # Apple and Cup never pass min_sim
    c = out[0]
    assert c.kind == "object" and c.stage == "semantic" and c.label == "Book"
    assert c.sim == pytest.approx(1.0, abs=1e-4) and np.allclose(c.position, book.position)
    # S by hand over the scored set (all carried + unassigned objects: Book, Apple, Cup all seen at tick 1)
    objs = mem.objects()
    sims = np.array([o.feature @ emb(enc, "Book") for o in objs], float)
    s_book = minmax(sims)[[o.id for o in objs].index(book.id)] + 1.0  # equal activeness: scaled to 1
    assert c.score == pytest.approx(s_book) and c.activeness == pytest.approx(math.exp(-0.1 * 29))
    # nothing similar enough to a query with no such object
    assert semantic_query(mem, emb(enc, "Laptop")) == []


def test_recency_breaks_ties_between_same_label_nodes(enc):
    mem = living_room(enc)
    old = by_label(mem, "Book")[0]
    (new_id,) = see(mem, enc, 40, [("Book", item(2.9, 0.0, 1.2))])  # another book, on the shelf, seen later
    out = semantic_query(mem, emb(enc, "Book"))
    assert [c.node_id for c in out] == [new_id, old.id]
    assert out[0].activeness == 1.0 and out[0].score > out[1].score
    # the old one still passes: its scaled similarity alone is 1 > theta_target (0.9)
    assert out[1].score == pytest.approx(1.0, abs=1e-3)


def test_threshold_and_top_k(enc):
    mem = living_room(enc)
    ids = [by_label(mem, "Book")[0].id]
    for t, x in ((40, 2.8), (50, 3.0), (60, 3.2)):
        ids += see(mem, enc, t, [("Book", item(x, 0.0, 1.2, s=0.1))])
    out = semantic_query(mem, emb(enc, "Book"))
    assert len(out) == 3 and [c.node_id for c in out] == ids[::-1][:3]  # newest first, three at most
    assert [c.node_id for c in semantic_query(mem, emb(enc, "Book"), config=RetrievalConfig(top_k=5))] == ids[::-1]
    strict = semantic_query(mem, emb(enc, "Book"), config=RetrievalConfig(theta_target=1.5, top_k=5))
    assert [c.node_id for c in strict] == [ids[-1]]  # only the fully recent one has S > 1.5
    assert all(c.score > 1.5 for c in strict)
    # min_sim is a floor on the raw cosine: the look-alike Cup (0.81 to Mug) passes at 0.7, not at 0.9
    mug = semantic_query(mem, emb(enc, "Mug"))
    assert [c.label for c in mug] == ["Cup"] and 0.7 < mug[0].sim < 0.9
    assert semantic_query(mem, emb(enc, "Mug"), config=RetrievalConfig(min_sim=0.9)) == []


def test_named_carrier_filter_restricts_to_its_children(enc):
    mem = living_room(enc)
    table_book = by_label(mem, "Book")[0]
    (sofa_book,) = see(mem, enc, 5, [("Book", item(-3.2, 0.0, 0.45))])
    sofa = by_label(mem, "Sofa")[0]
    assert mem.parent(sofa_book).id == sofa.id
    # no carrier named: both books are candidates, the newer (sofa, tick 5) first
    assert [c.node_id for c in semantic_query(mem, emb(enc, "Book"))] == [sofa_book, table_book.id]
    see(mem, enc, 35, [("Book", item(0.2, 0.0, 0.75))])  # the table book seen again: now the newer one
    assert semantic_query(mem, emb(enc, "Book"))[0].node_id == table_book.id
    # "the book on the sofa": only the sofa's children are scored
    out = semantic_query(mem, emb(enc, "Book"), carrier_emb=emb(enc, "Sofa"))
    assert [c.node_id for c in out] == [sofa_book]
    # a named carrier without the target: fall back to the whole memory
    out = semantic_query(mem, emb(enc, "Book"), carrier_emb=emb(enc, "Shelf"))
    assert [c.node_id for c in out] == [table_book.id, sofa_book]
    # a named carrier that is not in memory at all (Bed): the same fallback
    assert len(semantic_query(mem, emb(enc, "Book"), carrier_emb=emb(enc, "Bed"))) == 2


def test_unassigned_nodes_are_found_and_exclude_works(enc):
    mem = living_room(enc)
    (floating,) = see(mem, enc, 8, [("RemoteControl", item(0.0, -3.0, 0.9))])  # nothing under it
    assert floating in mem.unassigned
    out = semantic_query(mem, emb(enc, "RemoteControl"))
    assert [c.node_id for c in out] == [floating]
    assert semantic_query(mem, emb(enc, "RemoteControl"), exclude=[floating]) == []
    book = by_label(mem, "Book")[0]
    assert semantic_query(mem, emb(enc, "Book"), exclude={book.id}) == []


def test_carrier_nodes_as_targets(enc):
    mem = living_room(enc)
    fridge = by_label(mem, "Fridge")[0]
    out = semantic_query(mem, emb(enc, "Fridge"))
    assert [c.node_id for c in out] == [fridge.id] and out[0].kind == "object"
    assert semantic_query(mem, emb(enc, "Fridge"), config=RetrievalConfig(carriers_as_targets=False)) == []
    assert semantic_query(mem, emb(enc, "Chair")) == []  # no carrier "is" a chair (sofa/armchair-like < 0.93)


# ---------------------------------------------------------------- displacement vector (Eq. 1)


def trajectory_memory(enc, points, t0=1, now=None):
    mem = new_memory(enc)
    sights = walk(points, t0)
    mem.update(percept(now or sights[-1][0], agents=sights))
    return mem


def angle_deg(a, b):
    return math.degrees(math.acos(float(a @ b) / (np.linalg.norm(a) * np.linalg.norm(b))))


def test_displacement_vector_straight_and_l_shaped(enc):
    straight = trajectory_memory(enc, [(0.0, -2.0), (0.0, 3.0)])
    D = displacement_vector(straight, np.array([0.0, 0.0, 0.8]), k=8)
    assert D.shape == (2,) and angle_deg(D, np.array([0.0, 1.0])) < 1e-6
    # walked north to the object, then east: D points east (the way it went after passing the object)
    ell = trajectory_memory(enc, [(0.0, -2.0), (0.0, 0.0), (3.0, 0.0)])
    D = displacement_vector(ell, np.array([0.05, 0.05, 0.8]), k=8)
    assert angle_deg(D, np.array([1.0, 0.0])) < 1e-6
    # an L after the object: the later (more active) segments weigh more than the first ones
    turn = trajectory_memory(enc, [(0.0, 0.0), (0.0, 1.0), (3.0, 1.0)])
    D = displacement_vector(turn, np.array([0.0, 0.0]), k=8)
    assert D[0] > 0 and D[1] > 0 and D[0] > D[1]  # 4 steps north then 4 east, east weighted more
    # the same walk seen long ago: same direction (no underflow: A is evaluated at the window's last tick)
    old = trajectory_memory(enc, [(0.0, 0.0), (0.0, 1.0), (3.0, 1.0)], now=20000)
    assert np.allclose(displacement_vector(old, np.array([0.0, 0.0]), k=8), D)


def test_displacement_vector_none_cases(enc):
    mem = new_memory(enc)
    assert displacement_vector(mem, np.zeros(3)) is None  # no trajectory
    mem.update(percept(1, agents=[(1, (0.0, 0.0))]))
    assert displacement_vector(mem, np.zeros(3)) is None  # one point
    mem = trajectory_memory(enc, [(0.0, 0.0), (2.0, 0.0)])
    assert displacement_vector(mem, np.array([2.0, 0.0])) is None  # nothing after the closest point
    assert displacement_vector(mem, None) is None



def test_without_decay_the_trajectory_is_ordered_by_time(enc):
    """lambda = 0 (the "w/o decay" ablation) keeps the trajectory stage: the weights are the time differences,
    Eq. 1's lambda -> 0 limit, so D points the way the agent went (before: every weight 0, D None)."""
    mem = new_memory(enc, lambda_base=0.0)
    mem.update(percept(10, agents=walk([(0.0, 0.0), (2.0, 0.0)], 1)))
    assert angle_deg(displacement_vector(mem, np.zeros(3)), np.array([1.0, 0.0])) < 1e-6
    turn = new_memory(enc, lambda_base=0.0)
    turn.update(percept(20, agents=walk([(0.0, 0.0), (0.0, 1.0), (3.0, 1.0)], 1)))
    decayed = trajectory_memory(enc, [(0.0, 0.0), (0.0, 1.0), (3.0, 1.0)])
    d0, d1 = displacement_vector(turn, np.zeros(2), k=8), displacement_vector(decayed, np.zeros(2), k=8)
    assert d0[0] > d0[1] > 0 and angle_deg(d0, d1) < 10  # later steps weigh more, as with decay


# ---------------------------------------------------------------- sector (Eq. 2) and class affinity (Eq. 3)


def test_sector_keeps_the_half_plane_ahead(enc):
    D = np.array([1.0, 0.0])
    p0 = np.array([0.0, 0.0, 0.8])
    pts = np.array([[3, 0, 0], [2, 2, 0], [0.0, 2.0, 0], [-3, 0, 0], [-0.5, 3, 0], [1e-8, 0, 0]], float)
    assert sector_mask(D, p0, pts, math.pi).tolist() == [True, True, True, False, False, True]
    assert sector_mask(D, p0, pts, math.pi / 2).tolist() == [True, True, False, False, False, True]
    assert sector_mask(D, p0, pts, 2 * math.pi).all()
    # on the scene: the human walked east after the book; the sofa (west) and the table (behind the book) drop
    mem = living_room(enc)
    book = by_label(mem, "Book")[0]
    cands = relocation_candidates(mem, "Book", pos_last=book.position, encoder=enc)
    stage = {c.label: c.stage for c in cands}
    assert stage == {"Shelf": "trajectory", "Fridge": "trajectory", "Sofa": "explore", "DiningTable": "explore"}
    assert [c.stage for c in cands] == ["trajectory"] * 2 + ["explore"] * 2
    narrow = relocation_candidates(mem, "Book", pos_last=book.position, encoder=enc,
                                   config=RetrievalConfig(theta_R=math.pi / 2))
    assert [c.label for c in narrow if c.stage == "trajectory"] == ["Shelf"]  # fridge at ~50 deg drops
    excluded = relocation_candidates(mem, "Book", pos_last=book.position, encoder=enc,
                                     exclude=[by_label(mem, "Shelf")[0].id])
    assert [c.label for c in excluded if c.stage == "trajectory"] == ["Fridge"]
    # searched carriers leave the list, not the softmax: the fridge keeps its probability
    assert excluded[0].prob == pytest.approx(next(c.prob for c in cands if c.label == "Fridge"))


@pytest.mark.parametrize("center", [True, False])
def test_softmax_order_follows_affinity(enc, center):
    mem = new_memory(enc)
    see(mem, enc, 1, [("Shelf", furniture(3.0, 0.0, 0.9, 0.35, 1.2)), ("Sofa", furniture(-3.0, 0.0, 2.0, 0.9, 0.45)),
                      ("Fridge", furniture(0.0, 3.0, 0.75, 0.7, 1.8))])
    cfg = RetrievalConfig(affinity_center=center)
    cands = relocation_candidates(mem, "Book", pos_last=None, encoder=enc, config=cfg)
    assert [c.label for c in cands] == ["Shelf", "Fridge", "Sofa"]  # book -> shelf first, either way
    assert all(c.stage == "affinity" and c.kind == "carrier" for c in cands)
    # the order is the affinity cosine's, computed by hand
    prompt = enc.encode(["A receptacle where a book is most often placed"])[0].astype(float)
    if center:
        from hitmem_cli.vocabulary import CARRIED_CATEGORIES, CATEGORIES

        prompts = [f"A receptacle where a {CATEGORIES[c].text} is most often placed" for c in CARRIED_CATEGORIES]
        prompt = prompt - enc.encode(prompts).astype(float).mean(axis=0)
    aff = {lab: float(emb(enc, lab) @ prompt) for lab in ("Shelf", "Sofa", "Fridge")}
    assert [c.label for c in cands] == sorted(aff, key=lambda k: -aff[k])
    assert [c.sim for c in cands] == pytest.approx([aff[c.label] for c in cands], abs=1e-5)
    probs = np.array([c.prob for c in cands])
    assert probs.sum() == pytest.approx(1.0) and np.all(np.diff(probs) < 0)
    assert probs == pytest.approx(softmax([aff[c.label] for c in cands]))
    assert [c.score for c in cands] == [c.prob for c in cands]
    hot = relocation_candidates(mem, "Book", pos_last=None, encoder=enc,
                                config=RetrievalConfig(affinity_center=center, affinity_temperature=0.01))
    assert [c.label for c in hot] == [c.label for c in cands] and hot[0].prob > cands[0].prob


def test_sector_probabilities_sum_to_one_per_group(enc):
    mem = living_room(enc)
    book = by_label(mem, "Book")[0]
    cands = relocation_candidates(mem, "Book", pos_last=book.position, encoder=enc)
    for stage in ("trajectory", "explore"):
        assert sum(c.prob for c in cands if c.stage == stage) == pytest.approx(1.0)
    assert [c.label for c in cands[:2]] == ["Shelf", "Fridge"]


def test_affinity_centering_fixes_the_hub(enc):
    mem = new_memory(enc)
    see(mem, enc, 1, [("TowelHolder", furniture(0, 0, 0.6, 0.12, 1.2)), ("Bed", furniture(3, 0, 1.6, 2.0, 0.55))])
    F = np.stack([by_label(mem, "TowelHolder")[0].feature, by_label(mem, "Bed")[0].feature])
    raw = class_affinity(enc, "Pillow", F, center=False)
    cen = class_affinity(enc, "Pillow", F, center=True)
    assert raw[0] > raw[1] and cen[1] > cen[0]  # raw: the towel holder hub wins; centered: the bed
    assert affinity_vector(enc, "Pillow") is affinity_vector(enc, "Pillow")  # cached per encoder and category


def test_no_trajectory_falls_back_to_affinity_over_all_carriers(enc):
    mem = new_memory(enc)
    see(mem, enc, 1, [("DiningTable", furniture(0, 0, 1.2, 0.8, 0.75)), ("Book", item(0.2, 0.0, 0.75)),
                      ("Shelf", furniture(3.0, 0.0, 0.9, 0.35, 1.2)), ("Sofa", furniture(-3.0, 0.0, 2.0, 0.9, 0.45))])
    book = by_label(mem, "Book")[0]
    cands = relocation_candidates(mem, "Book", pos_last=book.position, encoder=enc)  # agent never seen
    assert len(cands) == 3 and {c.stage for c in cands} == {"affinity"}
    assert cands[0].label == "Shelf" and sum(c.prob for c in cands) == pytest.approx(1.0)
    assert relocation_candidates(new_memory(enc), "Book", pos_last=None, encoder=enc) == []


# ---------------------------------------------------------------- HitMemSearch end to end


def test_search_end_to_end(enc):
    mem = living_room(enc)
    book = by_label(mem, "Book")[0]
    table = by_label(mem, "DiningTable")[0]
    s = HitMemSearch(mem, "Book", encoder=enc)
    c1 = s.next()
    assert c1.kind == "object" and c1.node_id == book.id and c1.stage == "semantic"
    assert s.next().node_id == book.id  # asking again without reporting: the same answer
    s.report(c1, found=False)  # the human took it
    assert book.id not in mem and book.id not in {k.id for k in mem.children(table.id)}
    assert s.pruned == [book.id] and s.relocation_started and s.relocation_trigger == "conflict"
    assert np.allclose(s.pos_last, book.position)
    c2 = s.next()
    assert (c2.kind, c2.label, c2.stage) == ("carrier", "Shelf", "trajectory")
    s.report(c2, found=False)
    c3 = s.next()
    assert (c3.label, c3.stage) == ("Fridge", "trajectory")
    # walking there, the ego sees a book on the sofa (behind the sector): the fresh node comes first
    (fresh,) = see(mem, enc, 45, [("Book", item(-3.2, 0.1, 0.45))])
    c4 = s.next()
    assert (c4.kind, c4.node_id, c4.stage) == ("object", fresh, "semantic")
    s.report(c4, found=True)
    assert s.done and s.next() is None and s.result is c4 and s.relocation_found
    assert [(a["stage"], a["kind"], a["label"], a["found"]) for a in s.attempts] == [
        ("semantic", "object", "Book", False), ("trajectory", "carrier", "Shelf", False),
        ("semantic", "object", "Book", True)]
    rec = s.record()
    assert rec["pruned"] == [book.id] and rec["relocation_found"] and rec["found"]
    with pytest.raises(RuntimeError):
        s.report(c4, found=True)


def test_search_found_at_a_carrier_and_exhaustion(enc):
    mem = living_room(enc)
    s = HitMemSearch(mem, "Book", encoder=enc)
    s.report(s.next(), found=False)
    labels = []
    while (c := s.next()) is not None:
        labels.append((c.label, c.stage))
        s.report(c, found=False)
    # the sector first, then every other carrier once (our fallback to exploration), then None: explore
    assert labels == [("Shelf", "trajectory"), ("Fridge", "trajectory"), ("DiningTable", "explore"),
                      ("Sofa", "explore")]
    assert not s.done and not s.relocation_found and s.record()["found"] is False
    s2 = HitMemSearch(living_room(enc), "Book", encoder=enc)
    s2.report(s2.next(), found=False)
    c = s2.next()
    s2.report(c, found=True)
    assert s2.relocation_found and s2.result.kind == "carrier"


def test_search_found_first_try_is_not_relocation(enc):
    mem = living_room(enc)
    s = HitMemSearch(mem, "Book", encoder=enc)
    s.report(s.next(), found=True)
    assert s.done and not s.relocation_started and not s.relocation_found and s.pruned == []


def test_search_breaks_after_first_failure_unless_verify_all_top(enc):
    def two_books():
        mem = living_room(enc)
        see(mem, enc, 20, [("Book", item(-3.2, 0.0, 0.45))])  # a second, newer book on the sofa
        return mem

    mem = two_books()
    s = HitMemSearch(mem, "Book", encoder=enc)
    first = s.next()
    assert mem.node(first.node_id).position[0] < -3  # the newer one first
    s.report(first, found=False)
    assert s.next().kind == "carrier"  # Algorithm 1: break to relocation, the stale second book is not tried
    mem = two_books()
    s = HitMemSearch(mem, "Book", encoder=enc, config=RetrievalConfig(verify_all_top=True))
    s.report(s.next(), found=False)
    assert not s.relocation_started
    second = s.next()
    assert second.kind == "object" and second.label == "Book"
    s.report(second, found=False)
    assert s.next().kind == "carrier" and s.relocation_started and len(s.pruned) == 2


def test_search_target_never_in_memory(enc):
    mem = living_room(enc)
    s = HitMemSearch(mem, "Pillow", encoder=enc)
    c = s.next()
    assert c.kind == "carrier" and c.stage == "affinity" and s.pos_last is None
    assert s.relocation_started and s.relocation_trigger == "no_candidate"
    assert c.label == "Sofa"  # pillow -> sofa among table / shelf / fridge / sofa


def test_search_with_named_carrier(enc):
    mem = living_room(enc)
    (sofa_book,) = see(mem, enc, 5, [("Book", item(-3.2, 0.0, 0.45))])
    see(mem, enc, 35, [("Book", item(0.2, 0.0, 0.75))])  # the table book is the newer one
    assert HitMemSearch(mem, "Book", encoder=enc).next().node_id != sofa_book
    assert HitMemSearch(mem, "Book", encoder=enc, carrier_category="Sofa").next().node_id == sofa_book


def test_config_validation():
    with pytest.raises(ValueError):
        RetrievalConfig(top_k=0)
    with pytest.raises(ValueError):
        RetrievalConfig(theta_R=0.0)
    with pytest.raises(ValueError):
        RetrievalConfig(affinity_temperature=0.0)


# ---------------------------------------------------------------- honesty


def _imported_modules(path: Path, package: str) -> list[str]:
    """Absolute names of everything a file imports (relative imports resolved against its package)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    out: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = parts[: len(parts) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            out.append(mod)
            out += [f"{mod}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Call):  # importlib.import_module("...") / __import__("...")
            fn = node.func
            name = fn.attr if isinstance(fn, ast.Attribute) else fn.id if isinstance(fn, ast.Name) else ""
            if name in ("import_module", "__import__") and node.args and isinstance(node.args[0], ast.Constant):
                out.append(str(node.args[0].value))
    return out


def _is_sim(mod: str) -> bool:
    return mod == "hitmem_cli.sim" or mod.startswith("hitmem_cli.sim.")


def test_import_checker_catches_relative_and_absolute(tmp_path):
    bad = {"a.py": "from ..sim import env\n", "b.py": "import hitmem_cli.sim.world as w\n",
           "c.py": "from .. import sim\n", "d.py": "import importlib\nimportlib.import_module('hitmem_cli.sim')\n",
           "e.py": "from hitmem_cli.sim.env import DynaEnv\n"}
    for name, src in bad.items():
        (tmp_path / name).write_text(src)
        assert any(_is_sim(m) for m in _imported_modules(tmp_path / name, "hitmem_cli.methods")), name
    (tmp_path / "ok.py").write_text("from ..memory import graph\nfrom . import retrieval\nimport numpy\n")
    assert not any(_is_sim(m) for m in _imported_modules(tmp_path / "ok.py", "hitmem_cli.methods"))


def test_methods_never_import_sim():
    pkg_dir = ROOT / "hitmem_cli" / "methods"
    files = sorted(pkg_dir.rglob("*.py"))
    assert pkg_dir / "retrieval.py" in files
    for f in files:
        rel = f.relative_to(ROOT).with_suffix("")
        package = ".".join(rel.parts[:-1])  # a module's package; for __init__.py the package itself
        bad = [m for m in _imported_modules(f, package) if _is_sim(m)]
        assert not bad, f"{f.relative_to(ROOT)} imports {bad}"


def test_importing_retrieval_loads_no_sim():
    code = ("import sys, hitmem_cli.methods.retrieval; "
            "print(','.join(m for m in sys.modules if m.startswith('hitmem_cli.sim')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.strip() == ""


# ---------------------------------------------------------------- the components ablation: one mechanism off each


def test_components_ablation_variants_turn_off_one_mechanism_each(enc):
    """w/o hierarchy: a flat memory (every node a place, no named-carrier filter), trajectory and affinity still
    on; w/o decay: constant activeness, the trajectory sector still on; blind search: no sector, no affinity."""
    mem = living_room(enc)
    book = by_label(mem, "Book")[0]
    full = relocation_candidates(mem, "Book", pos_last=book.position, encoder=enc)
    assert {c.kind for c in full} == {"carrier"} and full[0].stage == "trajectory"
    flat_cfg = RetrievalConfig(hierarchy=False)
    flat = relocation_candidates(mem, "Book", pos_last=book.position, encoder=enc, config=flat_cfg)
    assert {c.kind for c in flat} == {"place"} and len(flat) == len(mem)  # every node, not just the 4 carriers
    assert {"trajectory", "explore"} == {c.stage for c in flat}  # the sector and the affinity order still apply
    assert {c.label for c in flat} >= {"Apple", "Cup", "DiningTable", "Shelf"}
    # the flat query ignores the named carrier: a cup named "on the sofa" is still the cup on the table
    sofa_emb = emb(enc, "Sofa")
    assert semantic_query(mem, emb(enc, "Cup"), carrier_emb=sofa_emb, config=flat_cfg)[0].label == "Cup"
    # blind search: the memory's places in a fixed order that ignores the trajectory and the affinity
    blind_cfg = RetrievalConfig(blind_search=True)
    blind = relocation_candidates(mem, "Book", pos_last=book.position, encoder=enc, config=blind_cfg)
    again = relocation_candidates(mem, "Book", pos_last=None, encoder=enc, config=blind_cfg)
    assert [c.node_id for c in blind] == [c.node_id for c in again]  # no use of where the target was
    assert {c.kind for c in blind} == {"place"} and {c.stage for c in blind} == {"explore"}
    assert [c.node_id for c in blind] != sorted(c.node_id for c in blind)  # not simply by id
    one_less = relocation_candidates(mem, "Book", pos_last=None, encoder=enc, config=blind_cfg,
                                     exclude=[blind[0].node_id])
    assert [c.node_id for c in one_less] == [c.node_id for c in blind[1:]]  # each place once
    # w/o decay: every node equally active, and the trajectory still gives the sector
    nodecay = new_memory(enc, lambda_base=0.0)
    see(nodecay, enc, 1, [("DiningTable", furniture(0, 0, 1.2, 0.8, 0.75)), ("Book", item(0.2, 0.0, 0.75)),
                          ("Shelf", furniture(3.0, 0.0, 0.9, 0.35, 1.2))])
    see(nodecay, enc, 30, agents=walk([(-2.0, -1.0), (0.2, -0.6), (2.0, -0.6)], 10))
    assert set(np.round(nodecay.activeness_many([n.id for n in nodecay]), 9)) == {1.0}
    b = by_label(nodecay, "Book")[0]
    cands = relocation_candidates(nodecay, "Book", pos_last=b.position, encoder=enc)
    assert cands[0].stage == "trajectory" and cands[0].label == "Shelf"  # east, the way the human went
