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
import dataclasses
import math
from typing import Any

from hitmem_cli.errors import HitmemError
from hitmem_cli.methods.retrieval import Candidate
from hitmem_cli.perception.types import Percept

PHASES = ("explore", "execute", "manipulate")


class Search(abc.ABC):
    """The search for one target, driven by the controller. ``look_around``: a method whose public code looks
    around before each query (DynaMem) sets it; the body then turns in place through its four headings, each view
    perceived, before every ``next()``."""

    look_around: bool = False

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

    @classmethod
    def canonical_params(cls, params: dict[str, Any]) -> dict[str, Any]:
        """``--set`` overrides with those that change nothing left out, so that two runs of the same configuration
        written differently are known to be the same episodes (``hitmem reproduce`` runs them once). Default: the
        overrides as given (a method that cannot tell says nothing is a no-op)."""
        return dict(params)

    def timing(self) -> dict[str, float]:
        """Wall-clock figures (milliseconds), kept apart in the row: they differ between runs."""
        return {}

    def snapshot(self) -> list[dict[str, Any]]:
        """The memory's nodes at the current tick, JSON-able, for drawing: dicts with ``id``, ``category``,
        ``role`` ("carrier", "carried" or None), ``position`` (3,), ``bbox_min`` / ``bbox_max`` (3,) (metres,
        world frame), ``activeness`` (A(v, now) in [0, 1], or None for a memory without decay) and ``parent``
        (the carrier's id or None). Reading it must not change the memory. Default: nothing to draw."""
        return []


def check_params(cls, params: dict[str, Any], method: str) -> dict[str, Any]:
    """``--set`` overrides for the fields of the config dataclass ``cls``, typed by each field's default: bools take
    only booleans, ints integral numbers, floats finite numbers, strings strings, optional fields also null;
    other fields (None defaults, callables) take the value as it is. Unknown names and wrong types are one-line
    HitmemErrors naming the parameter, raised before any episode runs (``bench.runner.check_method_options``
    builds the method)."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    out: dict[str, Any] = {}
    for key, value in params.items():
        if key not in fields:
            raise HitmemError(f"--set: unknown parameter '{key}' for {method} (known: {', '.join(sorted(fields))})")
        default = fields[key].default
        if value is None and "None" in str(fields[key].type):  # an optional field switched off (fov_deg: null)
            out[key] = None
            continue
        number = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
        if isinstance(default, bool):
            ok, kind = isinstance(value, bool), "true or false"
        elif isinstance(default, int):
            ok, kind = number and float(value).is_integer(), "an integer"
            value = int(value) if ok else value
        elif isinstance(default, float):
            ok, kind = number, "a number"
            value = float(value) if ok else value
        elif isinstance(default, str):
            ok, kind = isinstance(value, str), "a string"
        else:
            ok, kind = True, ""
        if not ok:
            raise HitmemError(f"--set: parameter '{key}' for {method} must be {kind}, got {value!r}")
        out[key] = value
    return out


def config_from_params(cls, params: dict[str, Any] | None, method: str):
    """The config dataclass ``cls`` with ``--set`` overrides (``check_params``); its own validation errors become
    HitmemErrors too."""
    kw = check_params(cls, dict(params or {}), method)
    try:
        return cls(**kw)
    except ValueError as e:
        raise HitmemError(f"--set: {method}: {e}") from None
