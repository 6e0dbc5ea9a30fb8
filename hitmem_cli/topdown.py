"""Top-down pictures of what the ego mapped and remembers: the ego map's occupancy, memory nodes, paths.

Shared by ``hitmem explore`` (its map.png) and the episode videos (``hitmem_cli.inspect.video``). It draws the
ego's own map (``explore.EgoMap``) and method snapshots (``MemoryMethod.snapshot``: dicts with category, role,
position, box, activeness, parent), never simulator state. Pillow's ``ImageDraw`` only: a video frame must draw
in milliseconds, which rules out matplotlib.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from PIL import Image, ImageDraw

UNKNOWN_RGB, FREE_RGB, OCCUPIED_RGB = (170, 170, 170), (250, 250, 250), (60, 60, 60)
CARRIER_RGB, CARRIED_RGB, UNASSIGNED_RGB, EDGE_RGB = (40, 90, 220), (240, 140, 20), (220, 30, 30), (90, 90, 200)
PATH_RGB = (20, 160, 60)

Colour = tuple[int, int, int]


class MapView:
    """A world window ``lo``..``hi`` (m, xy) drawn at ``px_per_m``; image rows run from +y (top) down."""

    def __init__(self, lo: Sequence[float], hi: Sequence[float], px_per_m: float):
        self.lo = np.asarray(lo, float)[:2]
        self.hi = np.asarray(hi, float)[:2]
        self.px_per_m = float(px_per_m)
        w, h = (self.hi - self.lo) * self.px_per_m
        self.size = (max(1, int(w + 1e-6)), max(1, int(h + 1e-6)))

    @classmethod
    def of_map(cls, ego_map, px_per_m: float) -> MapView:
        """The whole ego map: its cells' outer edges."""
        half = ego_map.cell_m / 2
        lo = np.array([ego_map.x0 - half, ego_map.y0 - half])
        return cls(lo, lo + np.asarray(ego_map.state.shape, float) * ego_map.cell_m, px_per_m)

    @classmethod
    def fit(cls, lo: Sequence[float], hi: Sequence[float], size_px: int) -> MapView:
        """A square ``size_px`` picture showing the box lo..hi whole, centred."""
        lo, hi = np.asarray(lo, float)[:2], np.asarray(hi, float)[:2]
        side = max(float(np.max(hi - lo)), 1e-3)
        mid = (lo + hi) / 2
        return cls(mid - side / 2, mid + side / 2, size_px / side)

    def px(self, x: float, y: float) -> tuple[float, float]:
        return (x - self.lo[0]) * self.px_per_m, (self.hi[1] - y) * self.px_per_m

    def occupancy(self, ego_map) -> Image.Image:
        """The ego map in this window: unknown grey, free white, occupied dark (nearest cell per pixel)."""
        from .explore import FREE, OCCUPIED

        st = ego_map.state
        w, h = self.size
        xs = self.lo[0] + (np.arange(w) + 0.5) / self.px_per_m
        ys = self.hi[1] - (np.arange(h) + 0.5) / self.px_per_m
        i = np.floor((xs - ego_map.x0) / ego_map.cell_m + 0.5).astype(int)
        j = np.floor((ys - ego_map.y0) / ego_map.cell_m + 0.5).astype(int)
        ok = (i >= 0) & (i < st.shape[0])
        ok_j = (j >= 0) & (j < st.shape[1])
        cells = st[np.clip(i, 0, st.shape[0] - 1)[None, :], np.clip(j, 0, st.shape[1] - 1)[:, None]]
        lut = np.array([UNKNOWN_RGB] * (max(FREE, OCCUPIED) + 1), np.uint8)
        lut[FREE], lut[OCCUPIED] = FREE_RGB, OCCUPIED_RGB
        img = lut[cells]
        img[~(ok_j[:, None] & ok[None, :])] = UNKNOWN_RGB
        return Image.fromarray(img)


def role_colour(node: dict) -> Colour:
    """Carriers blue, carried objects orange, objects without a carrier red."""
    if node.get("role") == "carrier":
        return CARRIER_RGB
    return CARRIED_RGB if node.get("parent") is not None else UNASSIGNED_RGB


def draw_nodes(draw: ImageDraw.ImageDraw, view: MapView, nodes: list[dict], colour: Callable[[dict], Colour],
               *, radius_px: int = 3) -> None:
    """Carriers as box outlines, other nodes as dots, carrier -> carried edges underneath."""
    by_id = {n["id"]: n for n in nodes}
    for n in nodes:
        parent = by_id.get(n.get("parent"))
        if parent is not None:
            draw.line([view.px(*n["position"][:2]), view.px(*parent["position"][:2])], fill=EDGE_RGB, width=1)
    for n in nodes:
        if n.get("role") == "carrier":
            draw_box(draw, view, n["bbox_min"], n["bbox_max"], colour(n), width=2)
    for n in nodes:
        if n.get("role") != "carrier":
            u, v = view.px(*n["position"][:2])
            draw.ellipse([u - radius_px, v - radius_px, u + radius_px, v + radius_px], fill=colour(n))


def draw_box(draw: ImageDraw.ImageDraw, view: MapView, lo: Sequence[float], hi: Sequence[float], colour: Colour,
             *, width: int = 2) -> None:
    (u0, v0), (u1, v1) = view.px(*lo[:2]), view.px(*hi[:2])
    draw.rectangle([min(u0, u1), min(v0, v1), max(u0, u1), max(v0, v1)], outline=colour, width=width)


def draw_path(draw: ImageDraw.ImageDraw, view: MapView, points: Sequence[Sequence[float]], colour: Colour = PATH_RGB,
              *, width: int = 2) -> None:
    if len(points) > 1:
        draw.line([view.px(p[0], p[1]) for p in points], fill=colour, width=width)
