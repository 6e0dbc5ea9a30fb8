"""HitMem as a method: the hierarchical temporal memory (``memory/``) plus Algorithm 1 (``methods/retrieval.py``).

Every frame of every phase updates the memory (continuous fusion). A carried target is searched with
:class:`~hitmem_cli.methods.retrieval.HitMemSearch` (hierarchical semantic query, verification, pruning on
conflict, two-stage relocation, fallback over the remaining carriers). A piece of furniture (the receptacle of a
Put, the fridge of an Open) is looked up among the carriers by label similarity; when the instruction names a
landmark next to it ("the side table next to the bed"), the carrier nearest a node of that landmark wins among
the equally similar ones.

Parameters (``--set key=value``) go to the memory (:class:`~hitmem_cli.memory.MemoryConfig`: theta_sem,
lambda_base, theta_sup, sigma_fwd, ...), to retrieval (:class:`~hitmem_cli.methods.retrieval.RetrievalConfig`:
alpha1, alpha2, theta_target, k_next, theta_R, ..., and the components ablation's ``hierarchy`` and
``blind_search``: retrieval adaptation 12). ``split_params`` routes them and rejects unknown keys.
"""

from __future__ import annotations

import dataclasses
import statistics
from typing import Any

import numpy as np

from hitmem_cli.errors import HitmemError
from hitmem_cli.memory import HierarchicalMemory, MemoryConfig
from hitmem_cli.methods.base import MemoryMethod, Search, check_params
from hitmem_cli.methods.retrieval import Candidate, HitMemSearch, RetrievalConfig
from hitmem_cli.perception.embeddings import CARRIER_PROMPT, THETA_SEM, label_text
from hitmem_cli.perception.types import Percept

NEAR_TIE = 0.05  # carriers within this cosine of the best are ordered by distance to the named landmark
NEAR_MIN_SIM = 0.9  # a node is the landmark when its feature is this close to the landmark's label


def split_params(params: dict[str, Any], extra: tuple[str, ...] = ()) -> tuple[dict, dict, dict]:
    """Route ``--set`` overrides to (MemoryConfig, RetrievalConfig, other) by field name, typed by each field's
    default (``check_params``; the ``extra`` names take booleans); unknown keys and wrong types raise."""
    mem_fields = {f.name for f in dataclasses.fields(MemoryConfig)} - {"carrier_embedding", "is_carrier", "support"}
    ret_fields = {f.name for f in dataclasses.fields(RetrievalConfig)}
    mem, ret, other = {}, {}, {}
    for k, v in params.items():
        if k in mem_fields:
            mem[k] = v
        elif k in ret_fields:
            ret[k] = v
        elif k in extra:
            if not isinstance(v, bool):
                raise HitmemError(f"--set: parameter '{k}' for hitmem must be true or false, got {v!r}")
            other[k] = v
        else:
            known = ", ".join(sorted(mem_fields | ret_fields | set(extra)))
            raise HitmemError(f"--set: unknown parameter '{k}' for hitmem (known: {known})")
    return check_params(MemoryConfig, mem, "hitmem"), check_params(RetrievalConfig, ret, "hitmem"), other


def memory_snapshot(memory: HierarchicalMemory) -> list[dict[str, Any]]:
    """Every node of the memory as ``MemoryMethod.snapshot`` describes it, activeness at ``memory.now``."""
    nodes = list(memory)
    act = memory.activeness_many([n.id for n in nodes]) if nodes else ()
    return [{"id": int(n.id), "category": n.label, "role": n.role, "position": _xyz(n.position),
             "bbox_min": _xyz(n.bbox_min), "bbox_max": _xyz(n.bbox_max), "activeness": round(float(a), 4),
             "parent": n.parent} for n, a in zip(nodes, act, strict=True)]


def _xyz(v: np.ndarray) -> list[float]:
    return [round(float(x), 3) for x in v]


class CarrierSearch(Search):
    """Furniture lookup: nodes by cosine to the category's label (>= ``min_sim``, the named-carrier floor of
    retrieval), the landmark tie-break, each visited once; nothing is pruned (furniture does not move)."""

    def __init__(self, memory: HierarchicalMemory, category: str, encoder, *, near: str | None = None,
                 min_sim: float = RetrievalConfig.carrier_filter_min_sim):
        self.memory, self.category, self.min_sim = memory, category, min_sim
        self.query = encoder.encode([label_text(category)])[0]
        self.near_q = encoder.encode([label_text(near)])[0] if near else None
        self.visited: set[int] = set()
        self.attempts: list[dict[str, Any]] = []
        self._done = False

    def next(self) -> Candidate | None:
        if self._done:
            return None
        rows = self.memory.feature_rows()
        sel = rows.select()
        if len(sel) == 0:
            return None
        ids, sim = rows.ids[sel], rows.dots(self.query)[sel]
        keep = [(float(s), int(i)) for s, i in zip(sim, ids, strict=True)
                if s >= self.min_sim and int(i) not in self.visited]
        if not keep:
            return None
        keep.sort(key=lambda t: (-t[0], t[1]))
        if self.near_q is not None:
            marks = [self.memory.node(int(i)).position[:2]
                     for i, s in zip(ids, rows.dots(self.near_q)[sel], strict=True) if s >= NEAR_MIN_SIM]
            if marks:
                best = keep[0][0]
                ties = [t for t in keep if t[0] >= best - NEAR_TIE]
                m = np.array(marks)

                def gap(t):
                    return float(np.min(np.linalg.norm(m - self.memory.node(t[1]).position[:2], axis=1)))

                ties.sort(key=lambda t: (gap(t), t[1]))
                keep = ties + [t for t in keep if t[0] < best - NEAR_TIE]
        s, nid = keep[0]
        n = self.memory.node(nid)
        return Candidate(kind="carrier", node_id=nid, label=n.label, position=n.position.copy(),
                         bbox_min=n.bbox_min.copy(), bbox_max=n.bbox_max.copy(), score=s, stage="semantic", sim=s)

    def report(self, candidate: Candidate, found: bool) -> None:
        self.visited.add(candidate.node_id)
        self.attempts.append(candidate.attempt(found))
        self._done = self._done or found

    def record(self) -> dict[str, Any]:
        return {"target": self.category, "attempts": [dict(a) for a in self.attempts], "found": self._done,
                "relocation_started": False, "relocation_found": False}


class HitMem(MemoryMethod):
    """The hierarchical temporal memory with multi-modal context-aware retrieval."""

    name = "hitmem"

    @classmethod
    def canonical_params(cls, params: dict[str, Any]) -> dict[str, Any]:
        """The overrides that differ from HitMem's defaults (the config dataclasses' fields, theta_sem the encoder's
        calibrated ``THETA_SEM``), typed as ``split_params`` types them: Fig. 5's ``lambda_base: 0.1`` is the
        default HitMem of Table 2."""
        mem, ret, other = split_params(dict(params))
        defaults = {f.name: f.default for cfg in (MemoryConfig, RetrievalConfig) for f in dataclasses.fields(cfg)}
        defaults["theta_sem"] = THETA_SEM
        missing = object()
        return {k: v for k, v in {**mem, **ret, **other}.items() if defaults.get(k, missing) != v}

    def __init__(self, encoder, params: dict[str, Any] | None = None):
        mem, ret, _ = split_params(dict(params or {}))
        self.encoder = encoder
        mem.setdefault("theta_sem", THETA_SEM)
        try:
            self.memory = HierarchicalMemory(MemoryConfig(carrier_embedding=encoder.encode([CARRIER_PROMPT])[0],
                                                          **mem))
            self.retrieval = RetrievalConfig(**ret)
        except ValueError as e:
            raise HitmemError(f"--set: hitmem: {e}") from None
        self.hierarchy = self.retrieval.hierarchy
        self._update_ms: list[float] = []

    def observe(self, percept: Percept, phase: str) -> None:
        self._update_ms.append(self.memory.update(percept).ms)

    def search(self, category: str, *, kind: str = "object", source: str | None = None,
               near: str | None = None) -> Search:
        if kind == "carrier":
            return CarrierSearch(self.memory, category, self.encoder, near=near,
                                 min_sim=self.retrieval.carrier_filter_min_sim)
        return HitMemSearch(self.memory, category, encoder=self.encoder, config=self.retrieval,
                            carrier_category=source if self.hierarchy else None)

    def stats(self) -> dict[str, Any]:
        m = self.memory
        return {"memory_nodes": len(m), "memory_carriers": len(m.carriers()), "trajectory_len": len(m.trajectory)}

    def timing(self) -> dict[str, float]:
        ms = self._update_ms
        return {"memory_update_ms_median": round(statistics.median(ms), 2) if ms else 0.0}

    def snapshot(self) -> list[dict[str, Any]]:
        return memory_snapshot(self.memory)
