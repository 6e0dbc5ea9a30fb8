"""In-process cache of pre-explorations: every method of a run replays the same exploration frames.

The exploration itself depends only on the scene and the start poses (it is deterministic), and its perception on
the seed and the noise settings, so the key is (scene, ego pose, human pose, seed, noise config). A hit gives the
exploration's ego steps, its percepts (masks dropped: memories use points, labels and embeddings; nothing acts on
a pixel of a past frame) and a private copy of the ego map. Only explorations that ended back on the start pose
are kept: then the world after the replay is the world after the real run, and only the clock moved on.
"""

from __future__ import annotations

import copy
import dataclasses
from collections import OrderedDict

from ..perception.types import Percept


class ExplorationCache:
    """A small LRU of pre-explorations (``size`` entries)."""

    def __init__(self, size: int = 4):
        self.size = size
        self._store: OrderedDict = OrderedDict()
        self.hits = self.misses = 0

    @staticmethod
    def key(env, task, seed: int, noise) -> tuple:
        poses = tuple(None if p is None else (p.position, p.heading_deg, p.horizon_deg)
                      for p in (task.ego, task.human))
        return env.scene.name, poses, int(seed), noise

    def get(self, key):
        """(steps, percepts, a fresh copy of the ego map) or None."""
        hit = self._store.get(key)
        if hit is None:
            self.misses += 1
            return None
        self.hits += 1
        self._store.move_to_end(key)
        steps, percepts, ego_map = hit
        return steps, percepts, copy.deepcopy(ego_map)

    def put(self, key, steps: int, percepts: list[Percept], ego_map, returned: bool = True) -> None:
        if not returned or self.size <= 0:
            return
        light = [dataclasses.replace(p, detections=tuple(dataclasses.replace(d, mask=None) for d in p.detections))
                 for p in percepts]
        self._store[key] = (steps, light, copy.deepcopy(ego_map))
        self._store.move_to_end(key)
        while len(self._store) > self.size:
            self._store.popitem(last=False)
