"""A memory method in 30 lines: remember where each label was seen last; look there, then nowhere else.

Run it:  PYTHONPATH=examples hitmem run --method latest_sighting:LatestSighting --tasks smoke
"""

from hitmem_cli.methods.base import MemoryMethod, Search
from hitmem_cli.methods.retrieval import Candidate


class _Once(Search):
    def __init__(self, cand):
        self.cand, self.attempts = cand, []

    def next(self):
        cand, self.cand = self.cand, None  # one place to look
        return cand

    def report(self, candidate, found):
        self.attempts.append(candidate.attempt(found))

    def record(self):
        found = any(a["found"] for a in self.attempts)
        return {"attempts": self.attempts, "found": found, "relocation_started": False, "relocation_found": False}


class LatestSighting(MemoryMethod):
    name = "latest_sighting"

    def __init__(self, encoder, params=None):
        self.last = {}  # label -> (tick, detection)

    def observe(self, percept, phase):
        for d in percept.detections:
            self.last[d.label] = (percept.tick, d)

    def search(self, category, *, kind="object", source=None, near=None):
        hit = self.last.get(category)
        cand = None if hit is None else Candidate(
            kind=kind, node_id=hit[0], label=category, position=hit[1].centroid, bbox_min=hit[1].points.min(0),
            bbox_max=hit[1].points.max(0), score=1.0, stage="semantic")
        return _Once(cand)

    def stats(self):
        return {"labels": len(self.last)}
