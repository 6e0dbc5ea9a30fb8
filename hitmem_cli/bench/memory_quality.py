"""Memory quality against ground truth (``hitmem explore``): how well a map built from frames matches the scene.

Evaluation code: it reads the simulator's ground truth, the memory never does. Definitions:

- A memory node *claims* a carried object when its label is a carried category. It matches a ground-truth object of
  that category whose box centre lies within ``MATCH_M`` (0.3 m) of the node's centroid; matching is greedy,
  nearest pairs first, one node per object.
- precision = matched claiming nodes / claiming nodes; recall = matched objects / objects the ego saw (at least
  ``SEEN_PX`` pixels in some frame; ``recall_all`` divides by every carried object in the scene instead).
- position error: mean centroid-to-box-centre distance of the matches.
- duplicates: claiming nodes left unmatched that lie within ``MATCH_M`` of an object already matched with their
  label, as a fraction of all nodes.
- edge accuracy: matched nodes whose parent node is a carrier node matching the object's true carrier (same
  category, centroid inside its box grown by 0.3 m), over matched nodes. The true carrier is the nearest
  receptacle up the containment chain whose category is a carrier: an apple in a bowl on a table belongs to the
  table, as HitMem's graph has two levels (carriers hold carried objects; a bowl is carried).
- role accuracy: nodes whose role (carrier / carried) agrees with their label's true role.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..vocabulary import CATEGORIES

MATCH_M = 0.3
SEEN_PX = 25


@dataclass(frozen=True)
class MemoryQuality:
    nodes: int
    claiming: int
    objects_seen: int
    objects_total: int
    precision: float
    recall: float
    recall_all: float
    position_error_m: float
    edge_accuracy: float
    duplicates: float
    role_accuracy: float
    missed: tuple[str, ...] = ()  # objects the ego saw that no node matches

    def to_json(self) -> dict:
        return {k: (round(v, 4) if isinstance(v, float) else list(v) if isinstance(v, tuple) else v)
                for k, v in asdict(self).items()}


def evaluate(memory, env, seen: set[str]) -> MemoryQuality:
    """Compare ``memory`` (a HierarchicalMemory) with the state of ``env``; ``seen``: object ids the ego saw."""
    cat, world = env.scene.catalog, env.world
    objects = [e.id for e in cat.of_role("carried")]
    centre = {o: np.mean(env.rules.object_aabb(o), axis=0) for o in objects}
    nodes = list(memory.nodes.values())
    claiming = [n for n in nodes if CATEGORIES.get(n.label) is not None and CATEGORIES[n.label].role == "carried"]
    pairs = sorted((float(np.linalg.norm(n.position - centre[o])), n.id, o) for n in claiming for o in objects
                   if cat[o].category == n.label)
    match: dict[int, str] = {}
    taken: set[str] = set()
    for d, nid, o in pairs:
        if d <= MATCH_M and nid not in match and o not in taken:
            match[nid] = o
            taken.add(o)
    dup = sum(1 for n in claiming if n.id not in match and any(
        o in taken and cat[o].category == n.label and np.linalg.norm(n.position - centre[o]) <= MATCH_M
        for o in objects))
    errors = [float(np.linalg.norm(memory.node(nid).position - centre[o])) for nid, o in match.items()]
    good_edges = 0
    for nid, o in match.items():
        parent = memory.parent(nid)
        rec = world.parent.get(o)
        while rec is not None and cat[rec].role != "carrier":
            rec = world.parent.get(rec)
        if parent is None or rec is None or parent.label != cat[rec].category:
            continue
        lo, hi = env.rules.object_aabb(rec)
        if np.all(parent.position >= lo - MATCH_M) and np.all(parent.position <= hi + MATCH_M):
            good_edges += 1
    roles = [n for n in nodes if n.label in CATEGORIES]
    role_ok = sum((CATEGORIES[n.label].role == "carrier") == n.is_carrier for n in roles)
    seen_objects = [o for o in objects if o in seen]
    return MemoryQuality(
        nodes=len(nodes), claiming=len(claiming), objects_seen=len(seen_objects), objects_total=len(objects),
        precision=len(match) / len(claiming) if claiming else 0.0,
        recall=len([o for o in taken if o in seen]) / len(seen_objects) if seen_objects else 0.0,
        recall_all=len(taken) / len(objects) if objects else 0.0,
        position_error_m=float(np.mean(errors)) if errors else 0.0,
        edge_accuracy=good_edges / len(match) if match else 0.0,
        duplicates=dup / len(nodes) if nodes else 0.0,
        role_accuracy=role_ok / len(roles) if roles else 0.0,
        missed=tuple(sorted(o for o in seen_objects if o not in taken)))


def seen_objects(obs, catalog, min_px: int = SEEN_PX) -> set[str]:
    """Carried objects with at least ``min_px`` pixels in an observation (ground truth, for recall)."""
    counts = np.bincount(obs.seg[obs.seg >= 0].ravel(), minlength=len(catalog.ids))
    return {catalog.ids[k] for k in np.flatnonzero(counts >= min_px) if catalog[catalog.ids[k]].role == "carried"}
