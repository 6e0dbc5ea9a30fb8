"""Episode inspection: what the ego did, as a video and a JSON trace (``hitmem run --record``, ``hitmem replay``).

:class:`Recorder` watches one episode through the controller's tracer hooks (``agent.controller``) and writes
``OUT/videos/<task>_s<seed>_<level>.gif`` (``inspect.video``) and ``OUT/traces/<same>.json`` (``inspect.trace``).
Recording changes nothing in the episode: the tracer only reads, the RGB images it turns on are not used by
perception, and the exploration runs live instead of from the cache (which replays the same frames); the row is
the same apart from wall times. ``inspect.replay`` re-runs one episode of a finished run with recording on.
This package is a viewer for people: it may import the simulator, but reads nothing from it but images.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from ..outputs import write_atomic
from .trace import EpisodeTrace, Tracer, relocation_sector
from .video import EpisodeVideo, VideoWriter


def record_paths(out: Path, task: str, seed: int, level: str) -> tuple[Path, Path]:
    """Where an episode's GIF and trace go: OUT/videos/<task>_s<seed>_<level>.gif, OUT/traces/<same>.json."""
    name = f"{task}_s{seed}_{level}"
    return Path(out) / "videos" / f"{name}.gif", Path(out) / "traces" / f"{name}.json"


def check_recordable(method: str, where: str) -> None:
    """Only memory methods run the controller that records; the expert (or an unknown name) is an error."""
    from ..bench.methods import MemoryMethodEpisode, method_episode
    from ..errors import HitmemError

    if not isinstance(method_episode(method), MemoryMethodEpisode):
        raise HitmemError(f"{where}: the {method} method is not recorded (only memory methods run the controller "
                          f"that records)")


class Recorder(Tracer):
    """The video and the trace of one episode, into ``out``; pass it as the controller's ``tracer``, run the
    episode inside :meth:`rendering`, then :meth:`save` the result."""

    def __init__(self, out: Path, env, task, method, *, seed: int, level: str, fps: float = 8.0,
                 scale: float = 1.0, human_every: int = 4):
        video_path, self.trace_path = record_paths(out, task.id, seed, level)
        self.env = env
        self.trace = EpisodeTrace(task, method.name, seed=seed, level=level)
        self.video = EpisodeVideo(method, VideoWriter(video_path, fps=fps, scale=scale), human_every=human_every)

    @contextmanager
    def rendering(self) -> Iterator[None]:
        """The environment renders RGB meanwhile (it is off for plain runs); restored after."""
        before = self.env.render_rgb
        self.env.render_rgb = True
        try:
            yield
        finally:
            self.env.render_rgb = before

    def on_frame(self, obs, percept, phase: str, ego_map) -> None:
        self.trace.on_frame(obs, percept, phase, ego_map)
        self.video.on_frame(obs, percept, phase, ego_map)

    def on_step(self, action, info: dict, phase: str) -> None:
        self.trace.on_step(action, info, phase)
        self.video.on_step(action, info, phase)

    def on_candidate(self, category: str, candidate, search) -> None:
        self.trace.on_candidate(category, candidate, search)
        self.video.on_candidate(category, candidate, search)

    def on_search(self, category: str, kind: str, entry: dict, tried: list) -> None:
        self.trace.on_search(category, kind, entry, tried)
        self.video.on_search(category, kind, entry, tried)

    def on_subgoal(self, subgoal, failure: str) -> None:
        self.trace.on_subgoal(subgoal, failure)

    def save(self, result) -> list[Path]:
        """Write the video(s) and the trace of the finished episode; returns the paths."""
        videos = self.video.close()
        vw = self.video.writer
        trace = self.trace.to_json(result, video={"files": [str(p) for p in videos], "fps": vw.fps,
                                                  "scale": vw.scale, "frame_ticks": self.video.ticks})
        write_atomic(self.trace_path, json.dumps(trace, indent=1))
        return [*videos, self.trace_path]


__all__ = ["EpisodeTrace", "EpisodeVideo", "Recorder", "Tracer", "VideoWriter", "check_recordable", "record_paths",
           "relocation_sector"]
