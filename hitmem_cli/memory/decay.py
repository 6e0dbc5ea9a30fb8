"""Temporal decay: the activeness A(v, t) of a memory node (paper, "Temporal Decay Mechanism").

Formulas, exactly as implemented (time is measured in ticks of the shared episode clock, one tick = one low-level
action of any agent):

    A(v, t)     = exp(-lambda(v) * max(0, t - T_last(v)))            in (0, 1]
    lambda(v)   = 0                                                   if v is a carrier (stationary structure)
                = lambda_base / eta(S_scene)                          if v is carried (or unassigned)
    eta(S)      = max(1, S / S_ref),   S = mapped area in m^2,  S_ref = 20 m^2 (about one AI2-THOR room)

so a one-room scene (<= 20 m^2) decays at lambda_base per tick and a 4-room house of 80 m^2 four times more slowly,
which is what the paper asks for ("slower decay in larger environments, preventing premature forgetting").
``t - T_last`` is clamped at 0 so that a query about a time before the last sighting still gives A = 1 (never > 1).

Mapped area S (``mapped_area_m2``): the area of the 2-D convex hull of the xy points handed in. The memory hands in
the xy corners of every node's axis-aligned box and every camera position it was given, one point kept per 0.5 m
cell (see ``HierarchicalMemory.mapped_area_m2``): that is the floor region the ego has mapped, it grows
monotonically while exploring, and it needs no ground truth. Fewer than three non-collinear points give S = 0
(so eta = 1).

Numerical note for retrieval: with lambda_base = 0.1 per tick, A underflows float64 to 0.0 after about 7450 ticks
without a sighting; ``log_activeness`` (= -lambda * dt) keeps the ordering where A itself would tie at 0.
"""

from __future__ import annotations

import numpy as np

ETA_REF_AREA_M2 = 20.0  # S_ref: area (m^2) at which eta starts to grow above 1


def eta(mapped_area_m2: float, ref_area_m2: float = ETA_REF_AREA_M2) -> float:
    """Scene factor eta(S) = max(1, S / S_ref): grows linearly with the mapped area, never below 1."""
    if ref_area_m2 <= 0:
        raise ValueError(f"ref_area_m2 must be > 0, got {ref_area_m2}")
    return max(1.0, float(mapped_area_m2) / float(ref_area_m2))


def decay_rate(is_carrier: bool, lambda_base: float, eta_value: float) -> float:
    """lambda(v): 0 for carriers, lambda_base / eta for everything else (carried and unassigned objects)."""
    if is_carrier:
        return 0.0
    return float(lambda_base) / max(float(eta_value), 1e-12)


def activeness(t: float | np.ndarray, t_last: float | np.ndarray, rate: float | np.ndarray) -> float | np.ndarray:
    """A = exp(-rate * max(0, t - t_last)); vectorised over numpy arrays, a float for scalar inputs."""
    dt = np.maximum(np.asarray(t, dtype=np.float64) - np.asarray(t_last, dtype=np.float64), 0.0)
    a = np.exp(-np.asarray(rate, dtype=np.float64) * dt)
    return float(a) if np.ndim(a) == 0 else a


def log_activeness(t: float | np.ndarray, t_last: float | np.ndarray, rate: float | np.ndarray) -> float | np.ndarray:
    """log A = -rate * max(0, t - t_last): same ordering as ``activeness`` without underflow."""
    dt = np.maximum(np.asarray(t, dtype=np.float64) - np.asarray(t_last, dtype=np.float64), 0.0)
    la = -np.asarray(rate, dtype=np.float64) * dt
    return float(la) if np.ndim(la) == 0 else la


def mapped_area_m2(xy: np.ndarray) -> float:
    """Area (m^2) of the convex hull of (K, 2) xy points; 0 when fewer than 3 points or all collinear."""
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    if len(xy) < 3:
        return 0.0
    from scipy.spatial import ConvexHull, QhullError  # scipy >= 1.11 exports QhullError here

    try:
        return float(ConvexHull(xy).volume)  # in 2-D, "volume" is the area
    except (QhullError, ValueError):
        return 0.0  # degenerate (collinear / duplicate) points: no area mapped yet
