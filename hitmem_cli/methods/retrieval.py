"""HitMem's multi-modal context-aware retrieval (paper, "Multi-Modal Context-aware Retrieval" and Algorithm 1).

Pure, deterministic functions over ``hitmem_cli.memory.HierarchicalMemory`` that *rank places to look*; navigating,
looking (verification) and manipulating are the controller's job. ``HitMemSearch`` is the per-target state machine
the controller drives: ``next()`` -> where to look, ``report(candidate, found)`` -> what it saw.

Map to the paper (Algorithm 1 line numbers of the appendix)
-----------------------------------------------------------
* Line 1, Parse(I) -> F_query, Cat_t: done by the planner; here ``query_emb`` = encode(label_text(Cat_t)), i.e.
  "a photo of a book" (the same phrasing node features are embedded with, ``perception.embeddings``), and
  ``carrier_emb`` = encode(label_text(carrier)) when the instruction names one ("the book on the sofa").
* Line 2, HierarchicalFilter(G_t) -> C_r, C_d, and the paragraph "Hierarchical Semantic Querying":
  ``semantic_query``. With a named carrier, the carriers whose feature is close to ``carrier_emb``
  (cos >= ``carrier_filter_min_sim``; ``named_carriers``) are filtered first and only *their* children are scored
  (top-down). If that yields no candidate, or no carrier is named, the traversal is top-down over every carrier's
  children plus the unassigned objects C_u (objects without a carrier edge, e.g. on the floor or whose support was
  never seen, must stay findable: the paper's C_d is our "carried", and we score C_d and C_u together).
* Line 4, S = a1 sim(F_i, F_query) + a2 A(v_i, t) with both terms min-max scaled to [0, 1] over the scored set
  (``minmax``); S is in [0, a1 + a2] = [0, 2].
* Line 5, TopK({v | S > theta_target}, 3): ``theta_target``, ``top_k``; plus our floor ``sim >= min_sim``.
* Lines 7-15, navigate / verify / prune / break: ``HitMemSearch.report``: an "object" candidate reported absent is
  pruned from the memory (``memory.prune``: the node and its carrier-carried edge go, V_t <- V_t \\ {v_i}) and the
  search switches to relocation (the ``break``). ``verify_all_top=True`` instead tries all top-k first.
* Lines 17-21 and Eq. 1, Stage 1: ``displacement_vector`` (c = argmin ||T[i] - pos_last||, tau_local = the k points
  after c, D = sum_m [A(c+m) - A(c)] [pos(c+m) - pos(c+m-1)]) and ``sector_mask`` (Eq. 2, the sector of angle
  theta_R around D seen from pos_last).
* Lines 23-29 and Eq. 3, Stage 2: ``class_affinity`` (cosine between the embedding of "A receptacle where a [Cat_t]
  is most often placed" and each carrier's feature) and ``softmax`` over C_cand; ``relocation_candidates`` sorts
  C_cand by P(v_j | Cat_t) descending (stage "trajectory").
* Line 30, Return Explore: after the sector's carriers we append every other carrier, by affinity (stage
  "explore"); ``next()`` returns None only when no carrier is left.

Adaptations (each a deliberate choice; defaults in ``RetrievalConfig``)
-----------------------------------------------------------------------
1. ``min_sim`` = 0.70, a floor on the *raw* cosine. Min-max scaling maps the best node of any scored set to 1, so
   without a floor an unrelated but recent object passes theta_target whenever the target is absent (after its
   node is pruned the next-best "cup" could be a book). Measured with MiniLM on "a photo of a {label}" over the 49
   carried categories (1176 pairs): same label ~1.0 (0.9998 with perception's embedding noise); unrelated pairs
   median 0.41, 99th percentile 0.63; only 8 pairs reach 0.70, 6 of them the look-alikes perception confuses
   (Cup/Mug 0.81, Knife/ButterKnife 0.81, Towel/HandTowel 0.92, Pen/Pencil 0.76, SaltShaker/PepperShaker 0.75,
   SoapBottle/SprayBottle 0.73) and Box/TissueBox, SoapBar/SoapBottle 0.82. So a target that perception
   mislabelled as its look-alike stays findable (the paper's Failure Case 3 is then possible, as in the paper);
   Pot/Kettle 0.698, Apple/Tomato 0.51 and everything else are never candidates. Encoder-specific.
2. ``theta_target`` = 0.9 (the paper gives no value). S > 0.9 admits the most similar node of the scored set
   whatever its age (its scaled sim is 1, so S >= 1 > 0.9: a target seen long ago is never lost to recency alone,
   while 1.0 with the paper's strict ">" would drop exactly that node when it is also the stalest), and admits a
   less similar node only with enough recency to make up for it (a look-alike at scaled sim 0.7 needs scaled
   A > 0.2). The semantic gate proper is ``min_sim``.
3. Min-max of a constant vector (one node, or all nodes seen at the same tick, or the no-decay ablation): all 1
   when the constant is > 0 (equally similar / equally recent is "fully" so: the term then shifts every S by the
   same amount and never reorders), all 0 when it is <= 0 (no similarity, or activeness underflowed to 0). Ties
   of S are broken by recency (larger last_seen first) and then by node id.
4. Named carrier: ``carrier_filter_min_sim`` = 0.93, just above the largest cosine between two *different*
   categories of the vocabulary (Towel/HandTowel and Towel/TowelHolder 0.92; carrier pairs at most ArmChair/Chair
   0.86, DiningTable/SideTable 0.84), so "on the table" does not pull in side tables; a carrier node seen mostly
   under that label still passes (fused n:1 with a look-alike label, cos ~0.95-0.98).
5. Targets that are carrier nodes (``carriers_as_targets``): when no object qualifies, carrier nodes are scored
   too, with the same 0.93 floor: a receptacle target (<Put, Apple, Fridge>) and objects the carrier test
   misclassifies (Spoon, HandTowel at THETA_SEM) are findable, while "towel" never selects the towel holder.
6. Eq. 1 evaluated without underflow: A is evaluated at t_ref = the tick of the last point of tau_local instead of
   now. For one decay rate A_now(i) = exp(-lambda (now - t_ref)) A_ref(i) for every point of the window, so D
   only changes by a positive factor: same direction, and it does not vanish when the walk is 7000+ ticks old.
   Sign: A grows with recency, so A(c+m) - A(c) > 0 and D points the way the agent walked *after* passing the
   object's last position (later segments weigh more: the stable trend, not the first step). Points are compared
   in xy (the agent moves on the floor). Exact ties of the closest point: the latest sighting (the last visit).
   With lambda = 0 (the "w/o decay" ablation) every A is 1 and every weight A(c+m) - A(c) is 0. The trajectory is
   then ordered by its time stamps instead: w_m = t(c+m) - t(c), the lambda -> 0 limit of Eq. 1's weights up to a
   positive factor (A(c+m) - A(c) ~ lambda A (t(c+m) - t(c))), so D keeps its direction and the trajectory stage
   stays on. The paper's "w/o decay" loses the decay ("stale and fresh observations weigh the same": the
   activeness term of S and the ghost down-weighting), not the trajectory. Before the protocols issue D was None
   there and relocation degraded to affinity order over all carriers.
7. ``k_next`` = 8: the agent moves MOVE_STEP_M = 0.25 m per tick, so 8 consecutive sightings are ~2 m of walk
   after the interaction point: long enough to average out the turn away from the carrier, short enough that a
   later bend of the path towards another room does not dominate (the paper gives no value).
8. Class affinity centering (``affinity_center=True``): the raw cosine between the affinity prompt and carrier
   label embeddings is dominated by a hub (REFERENCE.md section 1: "towel holder" ranks first for 26 of the 49
   carried categories). We subtract, per carrier, its mean affinity over the prompts of all carried categories of
   the vocabulary, i.e. use F_j . (E(Cat_t) - mean_c E(c)). Measured: a valid receptacle of the category
   (``vocabulary.PLACEMENT``) ranks first for 32/49 categories centered vs 18/49 raw (MRR 0.77 vs 0.63). The
   paper's CLIP image-text affinity does not need this; ``affinity_center=False`` is the paper's raw cosine.
9. Softmax temperature 1 (Eq. 3 as written). Centered affinities span ~0.2, so P is close to uniform; only its
   order is used (exploration order), and that does not depend on the temperature.
10. Carriers outside the sector follow the sector's carriers (stage "explore", by affinity, softmax over that
    set on its own; searched carriers leave the list but stay in the softmax, so P is always over the group).
    This is our stand-in for Algorithm 1's "Return Explore": after the standardized pre-exploration, frontier
    exploration has little left to find, while every mapped carrier is a place the object may now be. When D is
    None (agent never seen, nothing after the closest point, no pos_last because the target was never in memory)
    the affinity order runs over all carriers (stage "affinity").
11. Replanning: ``HitMemSearch.next()`` re-reads the memory every call (the controller keeps updating it while
    walking). After relocation began, a node of the target seen since then ("fresh": last_seen >= the tick at
    which relocation began) wins over the rest of the relocation list; stale semantic candidates that were not
    tried (verify_all_top=False) are not revisited.

12. The components ablation (paper Table 3), one mechanism off per variant. ``hierarchy=False`` ("w/o
    hierarchical structure"): the memory is read as a flat set of nodes: one semantic pass over every node (no
    named-carrier filter, no carriers-then-children traversal, carriers scored beside objects with ``min_sim``),
    and relocation ranks every node, not just carriers, by the same trajectory sector and affinity, each visited
    as a "place" (the target anywhere in view; the body still opens what opens there). ``blind_search=True`` (with
    ``lambda_base=0``: "w/o retrieval strategy and decay", the paper's "blind global search" whose "ineffective
    wandering exhausts the step limit"): after a conflict, no trajectory, sector or affinity: the places of the
    memory's nodes in a fixed pseudo-random order (a multiplicative hash of the node id), each once, until found or
    out of steps. Not the frontier explorer: after the standard pre-exploration it has little left to explore and
    returns at once, which would make the blind search shorter than the strategy it stands in for.

Imports: ``hitmem_cli.memory``, ``hitmem_cli.perception.embeddings`` (phrasing, affinity template, encoder type),
``hitmem_cli.vocabulary``, numpy. Never ``hitmem_cli.sim`` (the honesty rule; a test enforces it).
"""

from __future__ import annotations

import dataclasses
import math
import weakref
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from hitmem_cli.memory import decay
from hitmem_cli.memory.graph import HierarchicalMemory, Node
from hitmem_cli.perception.embeddings import TextEncoder, class_affinity_prompt, label_text, natural_label
from hitmem_cli.vocabulary import CARRIED_CATEGORIES

KIND_OBJECT = "object"
KIND_CARRIER = "carrier"
KIND_PLACE = "place"
STAGE_SEMANTIC = "semantic"
STAGE_TRAJECTORY = "trajectory"
STAGE_AFFINITY = "affinity"
STAGE_EXPLORE = "explore"
_EPS_D = 1e-9  # |D| below this (m, times activeness) counts as no direction
_EPS_POS = 1e-6  # a carrier this close (m, xy) to pos_last is inside every sector


@dataclass(frozen=True)
class RetrievalConfig:
    """Every knob of the retrieval; reasons in the module docstring (numbers refer to its "Adaptations")."""

    alpha1: float = 1.0  # paper: weight of the scaled similarity
    alpha2: float = 1.0  # paper: weight of the scaled activeness
    theta_target: float = 0.9  # S > this (S in [0, alpha1 + alpha2]); (2)
    top_k: int = 3  # paper: "up to three top-ranked nodes"
    min_sim: float = 0.70  # floor on the raw cosine sim(F_i, F_query), MiniLM-specific; (1)
    k_next: int = 8  # trajectory points after P_closest used for D (~2 m of walk); (7)
    theta_R: float = math.pi  # paper: sector angle
    affinity_temperature: float = 1.0  # Eq. 3 as written; (9)
    affinity_center: bool = True  # subtract each carrier's mean affinity over the vocabulary; (8)
    carrier_filter_min_sim: float = 0.93  # named-carrier filter and carrier-node targets; (4), (5)
    carriers_as_targets: bool = True  # score carrier nodes when no object qualifies; (5)
    verify_all_top: bool = False  # Algorithm 1 breaks to relocation after the first failed verification
    # ablation switches (DESIGN.md suites): affinity=False orders carriers by distance from pos_last instead of
    # class affinity ("trajectory only"); trajectory=False ignores the external agent's trajectory (no sector);
    # both False is "w/o retrieval strategy": after a conflict, the carriers nearest the last known position first
    affinity: bool = True
    trajectory: bool = True
    # the components ablation (paper Table 3; adaptation 12): hierarchy=False is a flat memory (one query over all
    # nodes, no named-carrier filter, every node a place to relocate to); blind_search=True replaces relocation by
    # blind wandering over the memory's places
    hierarchy: bool = True
    blind_search: bool = False

    def __post_init__(self) -> None:
        if self.top_k < 1:
            raise ValueError(f"top_k must be >= 1, got {self.top_k}")
        if self.k_next < 1:
            raise ValueError(f"k_next must be >= 1, got {self.k_next}")
        if not 0.0 < self.theta_R <= 2 * math.pi:
            raise ValueError(f"theta_R must be in (0, 2 pi], got {self.theta_R}")
        if self.affinity_temperature <= 0:
            raise ValueError(f"affinity_temperature must be > 0, got {self.affinity_temperature}")
        if self.alpha1 < 0 or self.alpha2 < 0:
            raise ValueError("alpha1 and alpha2 must be >= 0")


@dataclass(frozen=True, eq=False)  # holds arrays: identity equality
class Candidate:
    """A place to look.

    kind: "object" (a memory node believed to be the target: look at it) or "carrier" (a carrier to search on/in).
    stage: "semantic" (Algorithm 1 step 1), "trajectory" (inside the sector of D), "affinity" (no D: all carriers
    by affinity), "explore" (carriers outside the sector, after the sector's).
    score: S for "object" candidates, P(v | Cat_t) for carriers. sim: raw cosine to the query (objects) or the
    affinity used for the ordering (carriers; centered when ``affinity_center``). activeness: A(v, now) (objects).
    prob: the softmax probability (carriers; over the candidate's own group).
    """

    kind: str
    node_id: int
    label: str
    position: np.ndarray
    bbox_min: np.ndarray
    bbox_max: np.ndarray
    score: float
    stage: str
    sim: float | None = None
    activeness: float | None = None
    prob: float | None = None

    def attempt(self, found: bool) -> dict[str, Any]:
        """The record of one visit to this candidate, as searches keep it for the episode row."""
        return {"stage": self.stage, "kind": self.kind, "label": self.label, "node_id": int(self.node_id),
                "found": bool(found)}

    def summary(self) -> dict[str, Any]:
        """JSON-able view."""
        return {
            "kind": self.kind,
            "node_id": self.node_id,
            "label": self.label,
            "stage": self.stage,
            "position": [round(float(x), 3) for x in self.position],
            "score": round(float(self.score), 4),
            "sim": None if self.sim is None else round(float(self.sim), 4),
            "activeness": None if self.activeness is None else round(float(self.activeness), 4),
            "prob": None if self.prob is None else round(float(self.prob), 4),
        }


def _candidate(node: Node, kind: str, stage: str, score: float, **kw: float | None) -> Candidate:
    return Candidate(kind=kind, node_id=int(node.id), label=node.label, position=np.array(node.position, float),
                     bbox_min=np.array(node.bbox_min, float), bbox_max=np.array(node.bbox_max, float),
                     score=float(score), stage=stage, **kw)


def _unit(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64).ravel()
    n = float(np.linalg.norm(v))
    if n == 0:
        raise ValueError("query embedding must be non-zero")
    return v / n


# ---------------------------------------------------------------------------------------- step 1: semantic query


def minmax(x: Sequence[float] | np.ndarray) -> np.ndarray:
    """Min-max scaling to [0, 1]. A constant vector maps to all 1 if its value is > 0, else all 0 (docstring, 3)."""
    x = np.asarray(x, dtype=np.float64).ravel()
    if x.size == 0:
        return x.copy()
    lo, hi = float(x.min()), float(x.max())
    if not hi > lo:
        return np.full(x.shape, 1.0 if hi > 0 else 0.0)
    return (x - lo) / (hi - lo)


def named_carriers(memory: HierarchicalMemory, carrier_emb: np.ndarray, *,
                   config: RetrievalConfig = RetrievalConfig()) -> list[tuple[Node, float]]:
    """The carriers an instruction's carrier refers to: cos(F_c, carrier_emb) >= ``carrier_filter_min_sim``, best
    first (ties by id)."""
    e = _unit(carrier_emb)
    out = [(c, float(np.asarray(c.feature, np.float64) @ e)) for c in memory.carriers()]
    out = [(c, s) for c, s in out if s >= config.carrier_filter_min_sim]
    return sorted(out, key=lambda cs: (-cs[1], cs[0].id))


def _score(memory: HierarchicalMemory, ids: np.ndarray, sim: np.ndarray, last: np.ndarray, config: RetrievalConfig,
           exclude: set[int], floor: float, rate: float) -> list[Candidate]:
    """S over the nodes ``ids`` (cosine ``sim`` to the query, T_last ``last``) minus ``exclude``, with decay rate
    ``rate``; the kept ones, best first."""
    if exclude and len(ids):
        keep = ~np.isin(ids, list(exclude))
        ids, sim, last = ids[keep], sim[keep], last[keep]
    if len(ids) == 0:
        return []
    act = np.asarray(decay.activeness(memory.now, last, rate), dtype=np.float64).reshape(-1)
    S = config.alpha1 * minmax(sim) + config.alpha2 * minmax(act)
    keep = np.flatnonzero((S > config.theta_target) & (sim >= floor))
    keep = keep[np.lexsort((ids[keep], -last[keep], -S[keep]))][: config.top_k]  # S desc, newer, id
    return [_candidate(memory.node(int(ids[i])), KIND_OBJECT, STAGE_SEMANTIC, S[i], sim=float(sim[i]),
                       activeness=float(act[i])) for i in keep]


def semantic_query(memory: HierarchicalMemory, query_emb: np.ndarray, *, config: RetrievalConfig = RetrievalConfig(),
                   carrier_emb: np.ndarray | None = None, exclude: Iterable[int] = ()) -> list[Candidate]:
    """Algorithm 1 lines 2-5: hierarchical semantic query; up to ``top_k`` "object" candidates, best first.

    1. ``carrier_emb`` given: score only the children of ``named_carriers`` (best carrier first).
    2. Nothing there (or no carrier named): score every carrier's children (top-down, carriers by id) and the
       unassigned objects C_u.
    3. Still nothing and ``carriers_as_targets``: score the carrier nodes themselves, with the floor
       ``carrier_filter_min_sim`` instead of ``min_sim``.
    In each pass S = alpha1 minmax(sim) + alpha2 minmax(A) over that pass's scored set (``exclude``d ids are not
    part of it); kept: S > theta_target and sim >= the floor; order: S desc, then newer, then id. Every pass
    reads the memory's ``feature_rows`` (one product for all); every cosine is ``row_dots``', so a node's score
    does not depend on which pass, or which other nodes, it is scored with.
    """
    q = _unit(query_emb)
    excl = {int(i) for i in exclude}
    rate = memory.carried_rate()
    rows = memory.feature_rows()
    sim = rows.dots(q)
    if not config.hierarchy:  # a flat memory: every node in one pass (docstring, 12)
        sel = rows.select()
        return _score(memory, rows.ids[sel], sim[sel], rows.last[sel], config, excl, config.min_sim, rate)
    if carrier_emb is not None:
        kids = [k.id for c, _ in named_carriers(memory, carrier_emb, config=config) for k in memory.children(c.id)]
        sel = rows.rows_of(kids)
        out = _score(memory, rows.ids[sel], sim[sel], rows.last[sel], config, excl, config.min_sim, rate)
        if out:
            return out
    sel = rows.select(carriers=False)
    out = _score(memory, rows.ids[sel], sim[sel], rows.last[sel], config, excl, config.min_sim, rate)
    if out or not config.carriers_as_targets:
        return out
    sel = rows.select(carriers=True)
    return _score(memory, rows.ids[sel], sim[sel], rows.last[sel], config, excl, config.carrier_filter_min_sim, 0.0)


# ---------------------------------------------------------------------------------------- stage 1: trajectory


def displacement_vector(memory: HierarchicalMemory, pos_last: np.ndarray | None, *, k: int = 8) -> np.ndarray | None:
    """Eq. 1: the external agent's motion trend after passing pos_last, as an xy vector (2,), or None.

    c = argmin_i ||T[i] - pos_last|| (xy; exact ties: the latest); D = sum_{m=1..k} [A(c+m) - A(c)]
    [pos(c+m) - pos(c+m-1)] over the points that exist after c, with A evaluated at the tick of the last point
    used (same direction as at ``now``, no underflow; docstring, 6); with lambda = 0 the weights are the time
    differences t(c+m) - t(c) (docstring, 6). None when pos_last is None, the trajectory has fewer than 2 points,
    nothing follows c, or |D| ~ 0.
    """
    if pos_last is None:
        return None
    ticks, pos = memory.trajectory_arrays()
    if len(ticks) < 2:
        return None
    p = np.asarray(pos_last, dtype=np.float64).ravel()[:2]
    dist = np.linalg.norm(pos[:, :2] - p, axis=1)
    c = int(np.flatnonzero(dist <= dist.min())[-1])
    end = min(len(ticks) - 1, c + int(k))
    if end <= c:
        return None
    if memory.config.lambda_base > 0:
        act = memory.trajectory_activeness(t=float(ticks[end]))
        w = act[c + 1: end + 1] - act[c]
    else:  # no decay: ordered by time, Eq. 1's lambda -> 0 limit
        w = np.asarray(ticks[c + 1: end + 1], dtype=np.float64) - float(ticks[c])
    seg = pos[c + 1: end + 1, :2] - pos[c:end, :2]
    D = (w[:, None] * seg).sum(axis=0)
    if not float(np.linalg.norm(D)) > _EPS_D:
        return None
    return D


def sector_mask(D: np.ndarray, pos_last: np.ndarray, positions: np.ndarray, theta_R: float) -> np.ndarray:
    """Eq. 2: which positions (N, >=2) lie in the sector of angle theta_R around D seen from pos_last (xy).

    cos(D, p_i - pos_last) >= cos(theta_R / 2) (with 1e-9 slack, so theta_R = pi keeps the boundary line); a
    position within 1 micrometre of pos_last is kept (no direction to test)."""
    d = np.asarray(D, dtype=np.float64).ravel()[:2]
    p0 = np.asarray(pos_last, dtype=np.float64).ravel()[:2]
    v = np.asarray(positions, dtype=np.float64).reshape(len(positions), -1)[:, :2] - p0
    nv = np.linalg.norm(v, axis=1)
    nd = float(np.linalg.norm(d))
    with np.errstate(invalid="ignore", divide="ignore"):
        cos = (v @ d) / (nv * nd)
    return (nv <= _EPS_POS) | (cos >= math.cos(theta_R / 2) - 1e-9)


# ---------------------------------------------------------------------------------------- stage 2: class affinity

_AFFINITY_CACHE: weakref.WeakKeyDictionary[Any, dict[tuple[str, bool], np.ndarray]] = weakref.WeakKeyDictionary()


def affinity_vector(encoder: TextEncoder, target_category: str, *, center: bool = True) -> np.ndarray:
    """E(Cat_t) = encode(class_affinity_prompt(natural label)) (float64, (D,)); centered: minus the mean of E over
    the carried categories of the vocabulary (docstring, 8). Cached per encoder and category."""
    try:
        cache = _AFFINITY_CACHE.setdefault(encoder, {})
    except TypeError:  # an encoder that cannot be weakly referenced: no cache (the encoder caches strings anyway)
        cache = {}
    key = (target_category, bool(center))
    v = cache.get(key)
    if v is None:
        e = np.array(encoder.encode([class_affinity_prompt(natural_label(target_category))])[0], np.float64)
        if center:
            mkey = ("\0mean", True)
            mean = cache.get(mkey)
            if mean is None:
                prompts = [class_affinity_prompt(natural_label(c)) for c in CARRIED_CATEGORIES]
                mean = np.asarray(encoder.encode(prompts), np.float64).mean(axis=0)
                cache[mkey] = mean
            e = e - mean
        v = e
        v.setflags(write=False)
        cache[key] = v
    return v


def class_affinity(encoder: TextEncoder, target_category: str, features: np.ndarray, *,
                   center: bool = True) -> np.ndarray:
    """A_affinity(Cat_t, v_j) for carrier features (N, D): F_j . E(Cat_t) (centered or the raw cosine)."""
    F = np.atleast_2d(np.asarray(features, dtype=np.float64))
    return F @ affinity_vector(encoder, target_category, center=center)


def softmax(a: Sequence[float] | np.ndarray, temperature: float = 1.0) -> np.ndarray:
    """Eq. 3: exp(a_j / T) / sum_k exp(a_k / T) (numerically stable)."""
    z = np.asarray(a, dtype=np.float64).ravel() / float(temperature)
    if z.size == 0:
        return z
    z = np.exp(z - z.max())
    return z / z.sum()


def _ranked(nodes: list[Node], aff: np.ndarray, stage: str, temperature: float, exclude: set[int],
            kind: str = "carrier") -> list[Candidate]:
    """Softmax over the whole group (Eq. 3 normalises over C_cand), then drop the excluded (already searched)
    carriers: probabilities keep their meaning while the search walks down the list."""
    if not nodes:
        return []
    prob = softmax(aff, temperature)
    order = sorted(range(len(nodes)), key=lambda i: (-prob[i], -aff[i], nodes[i].id))
    return [_candidate(nodes[i], kind, stage, prob[i], sim=float(aff[i]), prob=float(prob[i]))
            for i in order if nodes[i].id not in exclude]


def relocation_candidates(memory: HierarchicalMemory, target_category: str, *, pos_last: np.ndarray | None,
                          encoder: TextEncoder, config: RetrievalConfig = RetrievalConfig(),
                          exclude: Iterable[int] = ()) -> list[Candidate]:
    """Algorithm 1 lines 17-29: carriers to search, in order.

    With D (``displacement_vector`` from pos_last): the carriers in the sector (Eq. 2) by P(v | Cat_t) (Eq. 3,
    softmax over that set), stage "trajectory"; then the others, by affinity, stage "explore". Without D: all
    carriers by affinity, stage "affinity". ``exclude``d carrier ids (already searched) are left out of the list,
    not of the softmax (each group's P sums to 1 over all of its carriers, searched or not).
    """
    excl = {int(i) for i in exclude}
    if config.blind_search:
        return blind_places(memory, excl)
    carriers = memory.carriers() if config.hierarchy else list(memory)  # flat: every node is a place (12)
    if not [c for c in carriers if c.id not in excl]:
        return []
    if config.affinity:
        F = np.stack([np.asarray(c.feature, np.float64) for c in carriers])
        aff = class_affinity(encoder, target_category, F, center=config.affinity_center)
    elif pos_last is not None:  # nearest the last known position first (softmax of minus the distance)
        aff = -np.linalg.norm(np.stack([c.position[:2] for c in carriers]) - np.asarray(pos_last)[:2], axis=1)
    else:
        aff = np.zeros(len(carriers))
    T = config.affinity_temperature
    D = displacement_vector(memory, pos_last, k=config.k_next) if config.trajectory else None
    kind = KIND_CARRIER if config.hierarchy else KIND_PLACE
    if D is None:
        return _ranked(carriers, aff, STAGE_AFFINITY, T, excl, kind)
    inside = sector_mask(D, np.asarray(pos_last), np.stack([c.position for c in carriers]), config.theta_R)
    idx_in = np.flatnonzero(inside)
    idx_out = np.flatnonzero(~inside)
    return (_ranked([carriers[i] for i in idx_in], aff[idx_in], STAGE_TRAJECTORY, T, excl, kind)
            + _ranked([carriers[i] for i in idx_out], aff[idx_out], STAGE_EXPLORE, T, excl, kind))


def blind_places(memory: HierarchicalMemory, exclude: set[int]) -> list[Candidate]:
    """The blind search (docstring, 12): every node's place, in a fixed pseudo-random order, stage "explore"."""
    nodes = sorted((n for n in memory if n.id not in exclude), key=lambda n: ((n.id * 2654435761) % 2**32, n.id))
    return [_candidate(n, KIND_PLACE, STAGE_EXPLORE, 0.0) for n in nodes]


# ---------------------------------------------------------------------------------------- the search


class HitMemSearch:
    """Algorithm 1 for one target, driven by the controller: ``c = next()`` (None: nothing left, explore), go and
    look, ``report(c, found)``; repeat until found. The memory may be updated between calls.

    Phases: semantic (the top semantic candidate, re-queried each call without the tried/pruned nodes; one try, or
    up to ``top_k`` with ``verify_all_top``) -> relocation (carriers from ``relocation_candidates`` without the
    searched ones; a fresh target node, seen since relocation began, always comes first). Relocation also starts
    when the semantic query has nothing from the outset (``relocation_trigger`` "no_candidate"; pos_last None).

    Records for the episode row (``record()``): ``attempts`` (dicts: stage, kind, label, node_id, found),
    ``pruned`` (node ids), ``relocation_started``, ``relocation_trigger`` ("conflict" | "no_candidate" | None),
    ``relocation_found`` (found at a carrier or a fresh node after relocation began), ``pos_last``.

    pos_last: the position of the pruned node with the latest last_seen (the most recent knowledge of where the
    target was: the first conflict's node, or a fresh node that turned out absent too); None while nothing was
    pruned. Candidates are recomputed on every ``next()`` (the same answer until something is reported or the
    memory changes).
    """

    def __init__(self, memory: HierarchicalMemory, target_category: str, *, encoder: TextEncoder,
                 config: RetrievalConfig = RetrievalConfig(), carrier_category: str | None = None):
        self.memory = memory
        self.target_category = target_category
        self.carrier_category = carrier_category
        self.encoder = encoder
        self.config = config
        self.query_emb = np.asarray(encoder.encode([label_text(target_category)])[0], np.float64)
        self.carrier_emb = (None if carrier_category is None
                            else np.asarray(encoder.encode([label_text(carrier_category)])[0], np.float64))
        self.attempts: list[dict[str, Any]] = []
        self.pruned: list[int] = []
        self.pos_last: np.ndarray | None = None
        self.relocation_started = False
        self.relocation_trigger: str | None = None
        self.relocation_found = False
        self.result: Candidate | None = None
        self.done = False
        self._pos_last_seen = -math.inf  # last_seen of the node pos_last came from
        self._tried_objects: set[int] = set()
        self._searched_carriers: set[int] = set()
        self._semantic_failures = 0
        self._relocation_tick = 0

    def _start_relocation(self, trigger: str) -> None:
        if not self.relocation_started:
            self.relocation_started = True
            self.relocation_trigger = trigger
            self._relocation_tick = self.memory.now

    def _semantic(self, top_k: int | None = None) -> list[Candidate]:
        cfg = self.config if top_k is None else dataclasses.replace(self.config, top_k=max(1, top_k))
        return semantic_query(self.memory, self.query_emb, config=cfg, carrier_emb=self.carrier_emb,
                              exclude=self._tried_objects | set(self.pruned))

    def next(self) -> Candidate | None:
        """The next place to look given the memory now; None when found or nothing is left to try."""
        if self.done:
            return None
        if not self.relocation_started:
            budget = self.config.top_k if self.config.verify_all_top else 1
            sem = self._semantic()
            if sem and self._semantic_failures < budget:
                return sem[0]
            self._start_relocation("conflict" if self._semantic_failures else "no_candidate")
        fresh = [c for c in self._semantic(top_k=len(self.memory))
                 if self.memory.node(c.node_id).last_seen >= self._relocation_tick]
        if fresh:
            return fresh[0]
        reloc = relocation_candidates(self.memory, self.target_category, pos_last=self.pos_last,
                                      encoder=self.encoder, config=self.config, exclude=self._searched_carriers)
        return reloc[0] if reloc else None

    def report(self, candidate: Candidate, found: bool) -> None:
        """What the controller saw at ``candidate``. Absent "object": prune the node (memory-observation conflict),
        remember its position as pos_last, go to relocation (after ``top_k`` tries with ``verify_all_top``).
        Absent "carrier": searched. found=True ends the search."""
        if self.done:
            raise RuntimeError("the search is over (the target was found)")
        self.attempts.append(candidate.attempt(found))
        nid = int(candidate.node_id)
        if found:
            self.done = True
            self.result = candidate
            self.relocation_found = self.relocation_started
            return
        if candidate.kind == KIND_OBJECT:
            self._tried_objects.add(nid)
            if nid in self.memory:
                node = self.memory.node(nid)
                if node.last_seen >= self._pos_last_seen:  # the most recent knowledge of where it was
                    self.pos_last = np.array(node.position, dtype=np.float64)
                    self._pos_last_seen = node.last_seen
                self.memory.prune(nid)
                self.pruned.append(nid)
            if not self.relocation_started:
                self._semantic_failures += 1
                if not self.config.verify_all_top or self._semantic_failures >= self.config.top_k:
                    self._start_relocation("conflict")
        else:
            self._searched_carriers.add(nid)

    def record(self) -> dict[str, Any]:
        """JSON-able summary for the episode row."""
        return {
            "target": self.target_category,
            "carrier": self.carrier_category,
            "attempts": [dict(a) for a in self.attempts],
            "pruned": list(self.pruned),
            "relocation_started": self.relocation_started,
            "relocation_trigger": self.relocation_trigger,
            "relocation_found": self.relocation_found,
            "found": self.done,
            "pos_last": None if self.pos_last is None else [round(float(x), 3) for x in self.pos_last],
        }
