"""The interface every memory method implements, and what the episode controller asks of it.

A method owns a memory built from perception output only (``perception.types.Percept``: detections with masks,
points, labels and embeddings; external-agent sightings). The controller (``hitmem_cli.agent``) is the ego's
body: it moves, looks, verifies and manipulates, and asks the method where to look:

- ``observe(percept, phase)`` after every frame the ego sees (pre-exploration, execution, the ticks while the
  external agent acts, the frame right after an object action). ``phase`` is one of :data:`PHASES`; a method
  decides what it does with each (DELTA keeps only pre-exploration, DovSG refreshes only around manipulation).
- ``search(category, source=..., near=...)`` starts the search for one target and returns a :class:`Search`:
  ``next()`` gives the next place to look (a :class:`~hitmem_cli.methods.retrieval.Candidate`) given the memory
  *now*, or None when the method has nothing left; ``report(candidate, found)`` tells it what the ego saw there.
  ``kind="carrier"`` asks for a piece of furniture (the receptacle of a Put, the fridge of an Open), which the
  method ranks among its carriers. Candidates are "object" (a remembered instance: verified near its box),
  "carrier" (furniture to scan, opened when it opens) or "place" (a location to look at, for searches beyond
  the memory: the target anywhere in view counts).
- ``stats()``: memory size and whatever the method wants in the episode row; ``timing()``: its wall-clock
  figures, which the row keeps apart (``timing``) so that rows of two runs compare equal without them.
- ``snapshot()``: the memory's nodes now, for pictures (``hitmem replay`` and ``hitmem run --record`` draw them
  on the episode video's map); optional, the default has nothing to draw.

Methods never see the simulator (the honesty rule of DESIGN.md): this package must not import ``hitmem_cli.sim``.
"""

from __future__ import annotations

import abc
from typing import Any

from hitmem_cli.methods.retrieval import Candidate
from hitmem_cli.perception.types import Percept

PHASES = ("explore", "execute", "manipulate")


class Search(abc.ABC):
    """The search for one target, driven by the controller."""

    @abc.abstractmethod
    def next(self) -> Candidate | None:
        """The next place to look, or None when there is none left."""

    @abc.abstractmethod
    def report(self, candidate: Candidate, found: bool) -> None:
        """What the ego saw at ``candidate``: the target (found) or not."""

    @abc.abstractmethod
    def record(self) -> dict[str, Any]:
        """JSON-able account of the search for the episode row: at least ``attempts`` (dicts with stage, kind,
        label, node_id, found), ``found``, ``relocation_started``, ``relocation_found``."""


class MemoryMethod(abc.ABC):
    """A memory method as the episode controller drives it."""

    name: str = ""

    @abc.abstractmethod
    def observe(self, percept: Percept, phase: str) -> None:
        """One frame's perception output."""

    @abc.abstractmethod
    def search(self, category: str, *, kind: str = "object", source: str | None = None,
               near: str | None = None) -> Search:
        """Start looking for ``category`` (``kind`` "object" or "carrier"); ``source``: the carrier the
        instruction says it is on or in; ``near``: a landmark category the instruction says it is next to."""

    @abc.abstractmethod
    def stats(self) -> dict[str, Any]:
        """Memory size and method-specific figures for the episode row (deterministic: no timings)."""

    def timing(self) -> dict[str, float]:
        """Wall-clock figures (milliseconds), kept apart in the row: they differ between runs."""
        return {}

    def snapshot(self) -> list[dict[str, Any]]:
        """The memory's nodes at the current tick, JSON-able, for drawing: dicts with ``id``, ``category``,
        ``role`` ("carrier", "carried" or None), ``position`` (3,), ``bbox_min`` / ``bbox_max`` (3,) (metres,
        world frame), ``activeness`` (A(v, now) in [0, 1], or None for a memory without decay) and ``parent``
        (the carrier's id or None). Reading it must not change the memory. Default: nothing to draw."""
        return []
