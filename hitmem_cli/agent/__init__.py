"""The ego's body for memory methods: pre-exploration, perception, planning, finding, verifying, manipulating.

``run_episode`` is what ``hitmem run`` calls for every memory method (``hitmem_cli.bench.methods.MemoryMethodEpisode``):
it builds the method from its class and options, and drives one episode with :class:`Controller`; with
``record`` (a folder) it also writes the episode's video and trace there (``hitmem_cli.inspect``).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from pathlib import Path
from typing import Any

from ..bench.episode import EpisodeResult
from ..bench.spec import TaskSpec
from .cache import ExplorationCache
from .controller import Controller, ControllerConfig

_CACHE = ExplorationCache()  # shared by every method run in this process


def run_episode(factory: Callable[..., Any], env, task: TaskSpec, *, seed: int = 0, level: str = "clear",
                planner: str | Any = "rule", params: dict | None = None, noise: str = "default",
                cache: ExplorationCache | None = _CACHE, record: str | Path | None = None) -> EpisodeResult:
    """One episode of the method ``factory(encoder, params)`` builds, with a planner name or instance. ``record``:
    a folder for the episode's video and trace; the row is the same with or without it (wall times aside)."""
    from ..bench.progress import phase
    from ..perception import get_encoder
    from ..planning import make_planner

    params = dict(params or {})
    noise_cfg = noise_config(noise, params)
    phase("text encoder and method")
    method = factory(get_encoder(), params)
    if isinstance(planner, str):
        planner = make_planner(planner)
    controller = partial(Controller, env, task, method, planner, seed=seed, level=level, noise=noise_cfg)
    if record is None:
        return controller(cache=cache).run()
    from ..inspect import Recorder

    recorder = Recorder(Path(record), env, task, method, seed=seed, level=level)
    with recorder.rendering():  # no cache: a replayed exploration has no frames, the trace lists every step
        result = controller(tracer=recorder).run()
    recorder.save(result)
    return result


NOISE_KEYS = ("agent_dropout", "agent_pos_sigma", "confusion_p")


def noise_config(noise: str, params: dict):
    """The perception noise for an episode: "default" or "none", with the ``--set`` overrides of NOISE_KEYS
    (removed from ``params``: they belong to perception, not to the method)."""
    import dataclasses

    from ..errors import HitmemError
    from ..perception import NoiseConfig

    if noise not in ("default", "none"):
        raise HitmemError(f"--noise: '{noise}' must be none or default")
    cfg = NoiseConfig.default() if noise == "default" else NoiseConfig.none()
    over = {k: params.pop(k) for k in NOISE_KEYS if k in params}
    bad = next((k for k, v in over.items() if isinstance(v, bool) or not isinstance(v, (int, float))), None)
    if bad:
        raise HitmemError(f"--set: {bad}: '{over[bad]}' is not a number")
    return dataclasses.replace(cfg, **{k: float(v) for k, v in over.items()}) if over else cfg


__all__ = ["Controller", "ControllerConfig", "ExplorationCache", "run_episode", "noise_config"]
