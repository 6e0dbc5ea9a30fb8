"""One small generic registry (methods, planners, ...): names -> objects, lazy "module:attr" entries, and
"Unknown method 'hitmen'. Did you mean: hitmem?" errors. It knows nothing of what it holds: the methods' registry
is ``bench.methods`` (which hands the runner each method's episode function), the planners' ``planning``."""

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
