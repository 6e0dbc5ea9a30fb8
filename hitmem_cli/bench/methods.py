"""The methods ``hitmem run --method`` knows: the expert, the memory methods and users' "package.module:Class".

A memory method's episode function is :class:`MemoryMethodEpisode`: the shared body (``agent.run_episode``) driving
the method's class. It lives here, beside the runner that calls it, so that the generic ``registry`` imports
nothing of the agent (before, registry -> agent -> planning -> registry closed a circle).
"""

from __future__ import annotations

import importlib

from ..errors import HitmemError
from ..registry import Registry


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
        from ..agent import run_episode

        return run_episode(self.method_class(), env, task, **options)

    def __repr__(self):
        return f"MemoryMethodEpisode({self.class_path!r})"


METHODS = Registry("method")
METHODS.register("expert", "hitmem_cli.bench.expert:run_episode")
# the probes read ground truth too (bench.probes); like the expert, never part of ``--method all``
PROBE_METHODS = {"nothing": "hitmem_cli.bench.probes:run_nothing",
                 "stale-oracle": "hitmem_cli.bench.probes:run_stale",
                 "fresh-oracle": "hitmem_cli.bench.probes:run_fresh"}
for _name, _path in PROBE_METHODS.items():
    METHODS.register(_name, _path)
MEMORY_METHODS = {
    "hitmem": "hitmem_cli.methods.hitmem:HitMem",
    "delta": "hitmem_cli.methods.delta:Delta",
    "conceptgraphs": "hitmem_cli.methods.conceptgraphs:ConceptGraphs",
    "dovsg": "hitmem_cli.methods.dovsg:DovSG",
    "dynamem": "hitmem_cli.methods.dynamem:DynaMem",
}
# variants of a method kept beside the paper's protocol: registered, not part of ``--method all``
EXTRA_METHODS = {"conceptgraphs-live": "hitmem_cli.methods.conceptgraphs:ConceptGraphsLive"}
for _name, _path in {**MEMORY_METHODS, **EXTRA_METHODS}.items():
    METHODS.register(_name, MemoryMethodEpisode(_path))


def method_episode(name: str):
    """A registered method's episode function, or a user's memory method class given as "package.module:Class"."""
    if ":" in name and name not in METHODS:
        return MemoryMethodEpisode(name)
    return METHODS.get(name)
