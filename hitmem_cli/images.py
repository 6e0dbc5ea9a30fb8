"""Turning depth and segmentation arrays into pictures people can read (PNG writing, colour maps)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

# Turbo colour map, sampled at 9 points and interpolated (Google's turbo; public-domain constants).
_TURBO = np.array([[48, 18, 59], [70, 107, 227], [40, 187, 236], [49, 242, 153], [162, 252, 60],
                   [237, 208, 58], [251, 128, 34], [208, 47, 4], [122, 4, 3]], dtype=np.float64)


def turbo(t: np.ndarray | float) -> np.ndarray:
    """Values in [0, 1] (clipped) -> uint8 RGB on the turbo ramp (0 dark blue, 1 dark red); shape (..., 3)."""
    t = np.clip(np.asarray(t, dtype=np.float64), 0, 1) * (len(_TURBO) - 1)
    lo = np.floor(t).astype(int).clip(0, len(_TURBO) - 2)
    frac = (t - lo)[..., None]
    return (_TURBO[lo] * (1 - frac) + _TURBO[lo + 1] * frac).astype(np.uint8)


def colorize_depth(depth: np.ndarray, max_m: float | None = None) -> np.ndarray:
    """(H, W) metres -> (H, W, 3) uint8, near = blue, far = red, no hit = black."""
    hit = depth > 0
    top = max_m or (float(depth[hit].max()) if hit.any() else 1.0)
    rgb = turbo(depth / max(top, 1e-6))
    rgb[~hit] = 0
    return rgb


def colorize_labels(seg: np.ndarray) -> np.ndarray:
    """(H, W) int labels -> (H, W, 3) uint8 with a distinct, stable colour per label; -1 is black."""
    out = np.zeros((*seg.shape, 3), dtype=np.uint8)
    ids = np.unique(seg)
    ids = ids[ids >= 0]
    if len(ids):
        # golden-ratio hues keep neighbouring labels apart; saturation cycles to separate similar hues
        lut = np.stack([_hsv((k * 0.61803398875) % 1.0, 0.55 + 0.2 * (k % 3), 0.95) for k in ids])
        hit = seg >= 0
        out[hit] = lut[np.searchsorted(ids, seg[hit])]
    return out


def _hsv(h: float, s: float, v: float) -> np.ndarray:
    i = int(h * 6) % 6
    f = h * 6 - int(h * 6)
    p, q, t = v * (1 - s), v * (1 - f * s), v * (1 - (1 - f) * s)
    r, g, b = [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q)][i]
    return (np.array([r, g, b]) * 255).astype(np.uint8)


def save_png(path: str | Path, image: np.ndarray) -> Path:
    from PIL import Image

    from .outputs import atomic_path

    path = Path(path)
    with atomic_path(path) as tmp:  # a reader never sees half a picture
        Image.fromarray(image).save(tmp, format=Image.registered_extensions().get(path.suffix.lower(), "PNG"))
    return path
