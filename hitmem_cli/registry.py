"""One small generic registry (methods, suites, metrics): names -> objects, lazy "module:attr" entries, and
"Unknown method 'hitmen'. Did you mean: hitmem?" errors."""

from __future__ import annotations

import difflib
import importlib
from collections.abc import Callable
from typing import Any

from .errors import HitmemError


class Registry:
    """Maps names to objects; an entry may be a "package.module:attr" string imported on first use."""

    def __init__(self, kind: str):
        self.kind = kind
        self._entries: dict[str, Any] = {}

    def register(self, name: str, obj: Any = None) -> Callable | Any:
        """``reg.register("x", obj)`` or ``@reg.register("x")``."""
        if name in self._entries:
            raise ValueError(f"{self.kind} '{name}' is registered twice")
        if obj is not None:
            self._entries[name] = obj
            return obj

        def deco(fn):
            self._entries[name] = fn
            return fn

        return deco

    def get(self, name: str) -> Any:
        if name not in self._entries:
            close = difflib.get_close_matches(name, list(self._entries), n=1, cutoff=0.5)
            hint = f" Did you mean: {close[0]}?" if close else ""
            raise HitmemError(f"Unknown {self.kind} '{name}'.{hint} Known: {', '.join(sorted(self._entries))}")
        obj = self._entries[name]
        if isinstance(obj, str):
            module, _, attr = obj.partition(":")
            obj = getattr(importlib.import_module(module), attr)
            self._entries[name] = obj
        return obj

    def names(self) -> list[str]:
        return sorted(self._entries)

    def __contains__(self, name: str) -> bool:
        return name in self._entries


class MemoryMethodEpisode:
    """The episode function of a memory method class ("package.module:Class", see ``hitmem_cli.methods.base``):
    ``fn(env, task, *, seed, level, planner, params, noise)`` runs one episode with the shared controller. A plain
    object holding a string, so process pools can pickle it."""

    def __init__(self, class_path: str):
        self.class_path = class_path

    def method_class(self):
        module, _, attr = self.class_path.partition(":")
        try:
            return getattr(importlib.import_module(module), attr)
        except (ImportError, AttributeError, ValueError, TypeError) as e:  # "x:", ":", a relative "..x:Y"
            raise HitmemError(f"--method: cannot load '{self.class_path}': {e}") from None

    def __call__(self, env, task, **options):
        from .agent import run_episode

        return run_episode(self.method_class(), env, task, **options)

    def __repr__(self):
        return f"MemoryMethodEpisode({self.class_path!r})"


METHODS = Registry("method")
METHODS.register("expert", "hitmem_cli.bench.expert:run_episode")
MEMORY_METHODS = {
    "hitmem": "hitmem_cli.methods.hitmem:HitMem",
    "delta": "hitmem_cli.methods.delta:Delta",
    "conceptgraphs": "hitmem_cli.methods.conceptgraphs:ConceptGraphs",
    "dovsg": "hitmem_cli.methods.dovsg:DovSG",
    "dynamem": "hitmem_cli.methods.dynamem:DynaMem",
}
for _name, _path in MEMORY_METHODS.items():
    METHODS.register(_name, MemoryMethodEpisode(_path))


def method_episode(name: str):
    """A registered method's episode function, or a user's memory method class given as "package.module:Class"."""
    if ":" in name and name not in METHODS:
        return MemoryMethodEpisode(name)
    return METHODS.get(name)
