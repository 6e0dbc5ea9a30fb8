"""Episode videos: the ego's RGB view beside a top-down map of what it knows, frame by frame.

``EpisodeVideo`` is a controller tracer (``inspect.trace.Tracer``). A frame is the ego's RGB view (400 x 400) and a
square map of the same height drawn with Pillow (``hitmem_cli.topdown``):

* the ego map's occupancy (unknown grey, free white, occupied dark);
* the method's memory (``MemoryMethod.snapshot``): carrier boxes and object dots coloured by activeness A on the
  turbo ramp (dark blue = A 0, stale; dark red = A 1, just seen; grey for a memory without decay), edges from
  carriers to what they carry;
* the ego's path during the execution (green) and its pose (an arrow);
* the external agent as perception saw it: its sightings since the episode began (``Percept.agents``, magenta
  dots, the latest ringed);
  the simulator's true pose is not drawn, so the map shows what the ego could know;
* the candidate being visited (yellow box) and, during HitMem's relocation, the sector of Eq. 2 (translucent cyan,
  apex pos_last, see ``inspect.trace.relocation_sector``).

Frames: every ego step of the execution; every ``human_every``-th tick of the external agent's bursts (the ego
stands still and watches); none of the pre-exploration (its map is the explorer's own: the first frame shows what
it mapped). The map's window is fixed at the first frame: the ego map's known cells plus a margin.

``VideoWriter`` writes a GIF with Pillow (downscaled by ``scale``, ``fps`` frames per second, a palette per frame)
and, when ``imageio`` and ``imageio_ffmpeg`` are importable, an MP4 of the full-size frames next to it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ..images import turbo
from ..topdown import MapView, draw_box, draw_nodes, draw_path
from .trace import Tracer, relocation_sector

EGO_RGB, AGENT_RGB, TARGET_RGB, NO_DECAY_RGB = (20, 160, 60), (200, 0, 200), (250, 200, 0), (150, 150, 150)
SECTOR_RGBA = (0, 190, 220, 60)
MARGIN_M = 0.5


@dataclass(frozen=True)
class _MapCopy:
    """The ego map's state at one frame (the live map keeps changing), as ``MapView.occupancy`` reads it."""

    state: np.ndarray
    x0: float
    y0: float
    cell_m: float


@dataclass(frozen=True)
class _Shot:
    """What one frame shows, kept until the frame is known to be an ego step or a kept external-agent tick."""

    tick: int
    rgb: np.ndarray | None
    pose: tuple
    phase: str
    ego_map: _MapCopy
    nodes: list
    n_path: int
    n_seen: int
    target: dict | None


def activeness_colour(node: dict) -> tuple[int, int, int]:
    a = node.get("activeness")
    return NO_DECAY_RGB if a is None else tuple(int(c) for c in turbo(a))


class VideoWriter:
    """Frames in, a GIF out (and an MP4 when imageio with ffmpeg is installed)."""

    def __init__(self, path: Path, *, fps: float = 8.0, scale: float = 1.0):
        self.path, self.fps, self.scale = Path(path), float(fps), float(scale)
        self.frames: list[Image.Image] = []
        self._mp4 = None
        self._mp4_path = self.path.with_suffix(".mp4")

    def add(self, frame: np.ndarray) -> None:
        img = Image.fromarray(frame)
        if self.scale != 1.0:
            img = img.resize((round(img.width * self.scale), round(img.height * self.scale)), Image.BILINEAR)
        self.frames.append(img.quantize(colors=256, method=Image.Quantize.FASTOCTREE))
        if len(self.frames) == 1:
            self._mp4 = open_mp4(self._mp4_path, self.fps)
        if self._mp4 is not None:
            self._mp4.append_data(frame)

    def close(self) -> list[Path]:
        """Write the files; returns their paths (none without frames)."""
        if not self.frames:
            return []
        from ..outputs import atomic_path

        with atomic_path(self.path) as tmp:
            self.frames[0].save(tmp, format="GIF", save_all=True, append_images=self.frames[1:],
                                duration=round(1000 / self.fps), loop=0)
        paths = [self.path]
        if self._mp4 is not None:
            self._mp4.close()
            paths.append(self._mp4_path)
        return paths


def open_mp4(path: Path, fps: float):
    """An imageio MP4 writer, or None when imageio or its ffmpeg are not installed (they are optional)."""
    try:
        import imageio.v2 as imageio
        import imageio_ffmpeg  # noqa: F401  (imageio's ffmpeg plugin needs it)
    except ImportError:
        return None
    path.parent.mkdir(parents=True, exist_ok=True)
    return imageio.get_writer(str(path), fps=fps, macro_block_size=16)


class EpisodeVideo(Tracer):
    """Draws the frames of one episode (module docstring) into a :class:`VideoWriter`."""

    def __init__(self, method, writer: VideoWriter, *, human_every: int = 4):
        self.method, self.writer, self.human_every = method, writer, max(1, int(human_every))
        self.ticks: list[int] = []  # the tick each written frame shows
        self._view: MapView | None = None
        self._path: list[tuple[float, float]] = []
        self._seen: list[tuple[float, float]] = []
        self._pending: list[_Shot] = []
        self._human = 0
        self._target: dict | None = None
        self._font = ImageFont.load_default()

    # ---- the tracer hooks ---------------------------------------------------------------------------------

    def on_frame(self, obs, percept, phase: str, ego_map) -> None:
        self._seen.extend(tuple(a.position[:2]) for a in percept.agents)
        if ego_map is None:  # pre-exploration: its sightings are drawn, its frames are not
            return
        self._path.append(tuple(obs.ego_pose[:2]))
        if self._view is None:
            self._view = _window(ego_map, obs.rgb.shape[0] if obs.rgb is not None else 400)
        copy = _MapCopy(ego_map.state.copy(), ego_map.x0, ego_map.y0, ego_map.cell_m)
        self._pending.append(_Shot(obs.tick, obs.rgb, tuple(obs.ego_pose), phase, copy, self.method.snapshot(),
                                   len(self._path), len(self._seen), self._target))

    def on_step(self, action, info: dict, phase: str) -> None:
        self._flush({f.tick for f in info["frames"]})

    def on_candidate(self, category: str, candidate, search) -> None:
        self._target = {"category": category, "label": candidate.label, "stage": candidate.stage,
                        "kind": candidate.kind, "bbox_min": candidate.bbox_min[:2].tolist(),
                        "bbox_max": candidate.bbox_max[:2].tolist(), "sector": relocation_sector(search)}

    def on_search(self, category: str, kind: str, entry: dict, tried: list) -> None:
        self._target = None

    def close(self) -> list[Path]:
        self._flush(set())
        return self.writer.close()

    # ---- frames -------------------------------------------------------------------------------------------

    def _flush(self, ego_ticks: set[int]) -> None:
        """Write the pending frames: the ego's steps all, the external agent's every ``human_every``-th."""
        for shot in self._pending:
            if shot.tick not in ego_ticks:
                self._human += 1
                if (self._human - 1) % self.human_every:
                    continue
            self.writer.add(self.compose(shot))
            self.ticks.append(shot.tick)
        self._pending = []

    def compose(self, shot: _Shot) -> np.ndarray:
        """The frame: the ego's view on the left, the map on the right, both of the view's height."""
        side = self._view.size[1]
        cam = shot.rgb if shot.rgb is not None else np.full((side, side, 3), 90, np.uint8)
        return np.concatenate([cam, np.asarray(self._draw_map(shot))], axis=1)

    def _draw_map(self, shot: _Shot) -> Image.Image:
        view = self._view
        pic = view.occupancy(shot.ego_map)
        draw = ImageDraw.Draw(pic, "RGBA")
        t = shot.target
        if t is not None and t["sector"] is not None:
            s = t["sector"]
            u, v = view.px(*s["apex"])
            r = 2 * max(view.size)
            draw.pieslice([u - r, v - r, u + r, v + r], start=-(s["direction_deg"] + s["half_angle_deg"]),
                          end=-(s["direction_deg"] - s["half_angle_deg"]), fill=SECTOR_RGBA)
            draw.line([(u - 5, v - 5), (u + 5, v + 5)], fill=(0, 120, 150), width=2)
            draw.line([(u - 5, v + 5), (u + 5, v - 5)], fill=(0, 120, 150), width=2)
        draw_nodes(draw, view, shot.nodes, activeness_colour)
        draw_path(draw, view, self._path[: shot.n_path], EGO_RGB)
        for x, y in self._seen[: shot.n_seen]:
            u, v = view.px(x, y)
            draw.ellipse([u - 2, v - 2, u + 2, v + 2], fill=AGENT_RGB)
        if shot.n_seen:
            u, v = view.px(*self._seen[shot.n_seen - 1])
            draw.ellipse([u - 6, v - 6, u + 6, v + 6], outline=AGENT_RGB, width=2)
        if t is not None:
            draw_box(draw, view, t["bbox_min"], t["bbox_max"], TARGET_RGB, width=3)
        self._draw_ego(draw, shot.pose)
        self._draw_text(draw, shot)
        return pic

    def _draw_ego(self, draw: ImageDraw.ImageDraw, pose) -> None:
        u, v = self._view.px(pose[0], pose[1])
        h = math.radians(pose[2])
        f, s = (math.cos(h), -math.sin(h)), (math.sin(h), math.cos(h))  # forward and sideways, image axes
        tip = (u + 10 * f[0], v + 10 * f[1])
        draw.polygon([tip, (u - 5 * f[0] + 6 * s[0], v - 5 * f[1] + 6 * s[1]),
                      (u - 5 * f[0] - 6 * s[0], v - 5 * f[1] - 6 * s[1])], fill=EGO_RGB, outline=(0, 60, 20))

    def _draw_text(self, draw: ImageDraw.ImageDraw, shot: _Shot) -> None:
        w, h = self._view.size
        t = shot.target
        lines = [f"tick {shot.tick}  {shot.phase}"]
        if t is not None:
            lines.append(f"{t['category']}: {t['kind']} {t['label']} ({t['stage']})")
        draw.rectangle([0, 0, w, 4 + 13 * len(lines)], fill=(255, 255, 255, 190))
        for k, line in enumerate(lines):
            draw.text((4, 2 + 13 * k), line, fill=(0, 0, 0), font=self._font)
        # legend: the activeness ramp and the marks
        x0, y0 = 4, h - 44
        draw.rectangle([0, y0 - 4, 190, h], fill=(255, 255, 255, 190))
        for i in range(80):
            draw.line([(x0 + 22 + i, y0), (x0 + 22 + i, y0 + 8)], fill=tuple(int(c) for c in turbo(i / 79)))
        draw.text((x0, y0 - 2), "A 0", fill=(0, 0, 0), font=self._font)
        draw.text((x0 + 106, y0 - 2), "1 (fresh)", fill=(0, 0, 0), font=self._font)
        marks = [("ego", EGO_RGB), ("human seen", AGENT_RGB), ("visiting", TARGET_RGB), ("sector", SECTOR_RGBA)]
        for k, (name, col) in enumerate(marks):
            x, y = x0 + 92 * (k % 2), y0 + 14 + 13 * (k // 2)
            draw.rectangle([x, y + 2, x + 8, y + 10], fill=col)
            draw.text((x + 12, y), name, fill=(0, 0, 0), font=self._font)


def _window(ego_map, size_px: int) -> MapView:
    """The known part of the ego map plus a margin, as a square of ``size_px``."""
    from ..explore import UNKNOWN

    known = np.argwhere(ego_map.state != UNKNOWN)
    if len(known) == 0:
        known = np.zeros((1, 2), int)
    origin = np.array([ego_map.x0, ego_map.y0])
    lo = origin + known.min(axis=0) * ego_map.cell_m - MARGIN_M
    hi = origin + known.max(axis=0) * ego_map.cell_m + MARGIN_M
    return MapView.fit(lo, hi, size_px)
