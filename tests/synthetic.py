"""Synthetic geometry shared by the memory, retrieval and baseline tests."""

from __future__ import annotations

import numpy as np

ALL_FACES = ("top", "bottom", "xmin", "xmax", "ymin", "ymax")


def box(lo, hi, step=0.025, faces=ALL_FACES) -> np.ndarray:
    """Surface points of an axis-aligned box on a ``step`` grid (a subset of its faces), unique, sorted."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    out = []
    for f in faces:
        axis = {"top": 2, "bottom": 2, "xmin": 0, "xmax": 0, "ymin": 1, "ymax": 1}[f]
        value = hi[axis] if f in ("top", "xmax", "ymax") else lo[axis]
        a, b = [i for i in range(3) if i != axis]
        A, B = np.meshgrid(np.arange(lo[a], hi[a] + 1e-9, step), np.arange(lo[b], hi[b] + 1e-9, step), indexing="ij")
        p = np.zeros((A.size, 3))
        p[:, axis], p[:, a], p[:, b] = value, A.ravel(), B.ravel()
        out.append(p)
    return np.unique(np.round(np.concatenate(out), 6), axis=0)
