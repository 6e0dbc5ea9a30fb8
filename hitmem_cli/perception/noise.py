"""Seeded noise models of perception: missed detections, look-alike label confusion, depth, embedding and
external-agent tracking noise.

Every sampler takes a ``numpy.random.Generator`` (never the global RNG), so a percept is a pure function of the
frame and the generator's state. ``NoiseConfig.none()`` is perfect perception (every mask of at least
``min_pixels`` is detected with its true label, exact depth, unperturbed embeddings); ``NoiseConfig.default()``
is the realistic model the benchmark uses. The tracking ablations (paper Table 4) start from the default and set
``agent_pos_sigma=0.02`` or ``agent_dropout=0.3`` (``dataclasses.replace``).

Detection probability of a mask (independent per instance and frame)::

    p = sigmoid((pixels - detect_px50) / detect_px_scale)        # small masks get missed
      * sigmoid((detect_d50 - distance) / detect_d_scale)         # far objects get missed
      * sigmoid((thickness - detect_thin50) / detect_thin_scale)  # slender profiles get missed

with ``thickness = pixels / hypot(bbox_w, bbox_h)``, the mean width of the mask across its long axis in pixels
(a plate seen edge-on or a pencil is 2-4 px thick; an apple at 1.5 m about 7). Masks below ``min_pixels`` are
never detected (ConceptGraphs' 25-pixel filter). Set the *50 parameters to -inf / +inf to switch a term off
(``none()`` does); p is then exactly 1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def _sigmoid(x):
    with np.errstate(over="ignore"):
        return 1.0 / (1.0 + np.exp(-np.asarray(x, dtype=np.float64)))


@dataclass(frozen=True)
class NoiseConfig:
    """Parameters of the perception noise model (defaults = ``NoiseConfig.default()``).

    min_pixels: masks smaller than this are never detected (ConceptGraphs uses 25).
    detect_px50, detect_px_scale: pixel count at which the size term is 0.5, and its softness (pixels).
        Defaults 40 / 12: 60 px -> 0.84, 100 px -> 0.99.
    detect_d50, detect_d_scale: distance (median mask depth, m) at which the distance term is 0.5, and its
        softness (m). Defaults 5.0 / 0.5: 3 m -> 0.98, 4 m -> 0.88, 5 m -> 0.5.
    detect_thin50, detect_thin_scale: mask thickness (px) at which the slenderness term is 0.5, and its softness.
        Defaults 2.5 / 0.75: 3 px -> 0.66, 5 px -> 0.97.
    confusion_p: probability that a category with look-alikes (``vocabulary.LOOKALIKES``: Cup/Mug,
        SaltShaker/PepperShaker, ...) is reported as one of them (uniformly). Default 0.1.
    depth_sigma0, depth_sigma_per_m: per-pixel Gaussian depth noise sigma = sigma0 + per_m * depth (m), applied
        along the pixel's ray before back-projection. Defaults 0.005 m + 0.01 * d (2.5 cm at 2 m per pixel;
        voxel averaging removes most of it from centroids).
    embed_sigma: expected norm of the isotropic Gaussian added to a detection's label embedding before
        re-normalising (per-component std embed_sigma / sqrt(dim)); cosine to the clean vector ~ 1 - sigma^2/2.
        Default 0.02.
    agent_pos_sigma: Gaussian noise (m, per horizontal axis) on an external-agent sighting's ground point.
        Default 0.0; the noisy-trajectory ablation uses 0.02.
    agent_dropout: probability that a sighting of the external agent is dropped (frame loss). Default 0.0; the
        dropout ablation uses 0.3.
    """

    min_pixels: int = 25
    detect_px50: float = 40.0
    detect_px_scale: float = 12.0
    detect_d50: float = 5.0
    detect_d_scale: float = 0.5
    detect_thin50: float = 2.5
    detect_thin_scale: float = 0.75
    confusion_p: float = 0.1
    depth_sigma0: float = 0.005
    depth_sigma_per_m: float = 0.01
    embed_sigma: float = 0.02
    agent_pos_sigma: float = 0.0
    agent_dropout: float = 0.0

    def __post_init__(self):
        for name in ("confusion_p", "agent_dropout"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"NoiseConfig.{name} must be a probability in [0, 1], got {v}")
        for name in ("detect_px_scale", "detect_d_scale", "detect_thin_scale"):
            if not getattr(self, name) > 0:
                raise ValueError(f"NoiseConfig.{name} must be > 0, got {getattr(self, name)}")
        for name in ("min_pixels", "depth_sigma0", "depth_sigma_per_m", "embed_sigma", "agent_pos_sigma"):
            if getattr(self, name) < 0:
                raise ValueError(f"NoiseConfig.{name} must be >= 0, got {getattr(self, name)}")

    @classmethod
    def none(cls) -> NoiseConfig:
        """Perfect perception: nothing missed above min_pixels, true labels, exact depth, clean embeddings."""
        return cls(detect_px50=-math.inf, detect_d50=math.inf, detect_thin50=-math.inf, confusion_p=0.0,
                   depth_sigma0=0.0, depth_sigma_per_m=0.0, embed_sigma=0.0, agent_pos_sigma=0.0,
                   agent_dropout=0.0)

    @classmethod
    def default(cls) -> NoiseConfig:
        """The realistic default model (the documented field defaults)."""
        return cls()

    # ---- the models -------------------------------------------------------------------------------------------

    def detection_probability(self, pixels, distance, thickness) -> np.ndarray:
        """p(detected) per mask (arrays broadcast); 0 below min_pixels."""
        pixels = np.asarray(pixels, dtype=np.float64)
        with np.errstate(invalid="ignore"):  # inf - inf (no depth, term switched off) -> nan -> 0 below
            p = (_sigmoid((pixels - self.detect_px50) / self.detect_px_scale)
                 * _sigmoid((self.detect_d50 - np.asarray(distance, np.float64)) / self.detect_d_scale)
                 * _sigmoid((np.asarray(thickness, np.float64) - self.detect_thin50) / self.detect_thin_scale))
        return np.where((pixels < self.min_pixels) | np.isnan(p), 0.0, p)

    def sample_detected(self, rng: np.random.Generator, p: np.ndarray) -> np.ndarray:
        """Bernoulli draws, one per mask (always consumes len(p) uniforms)."""
        return rng.random(len(p)) < p

    def sample_labels(self, rng: np.random.Generator, labels: list[str]) -> list[str]:
        """Perceived labels: each confused with a look-alike with probability confusion_p (2 uniforms each)."""
        from hitmem_cli.vocabulary import LOOKALIKES

        u = rng.random((len(labels), 2))
        out = []
        for lab, (a, b) in zip(labels, u, strict=True):
            alts = LOOKALIKES.get(lab, ())
            out.append(alts[int(b * len(alts))] if alts and a < self.confusion_p else lab)
        return out

    @property
    def has_depth_noise(self) -> bool:
        return self.depth_sigma0 > 0 or self.depth_sigma_per_m > 0

    def noisy_depth(self, rng: np.random.Generator, depth: np.ndarray) -> np.ndarray:
        """Depth with per-pixel Gaussian noise, sigma = sigma0 + per_m * d (returned unchanged when both are 0)."""
        if not self.has_depth_noise:
            return depth
        sigma = self.depth_sigma0 + self.depth_sigma_per_m * depth
        return depth + sigma * rng.standard_normal(depth.shape, dtype=np.float32)

    def perturb_embeddings(self, rng: np.random.Generator, vecs: np.ndarray) -> np.ndarray:
        """(n, d) unit rows plus isotropic noise of expected norm embed_sigma, re-normalised; float32."""
        vecs = np.asarray(vecs, dtype=np.float32)
        if self.embed_sigma <= 0 or len(vecs) == 0:
            return vecs.copy()
        d = vecs.shape[1]
        out = vecs + (self.embed_sigma / math.sqrt(d)) * rng.standard_normal(vecs.shape).astype(np.float32)
        out /= np.linalg.norm(out, axis=1, keepdims=True)
        return out

    def agent_observation(self, rng: np.random.Generator, position: np.ndarray) -> np.ndarray | None:
        """The reported ground point of an external-agent sighting, or None when dropped (3 draws always)."""
        u = rng.random()
        n = rng.standard_normal(2)
        if u < self.agent_dropout:
            return None
        pos = np.array(position, dtype=np.float64)
        if self.agent_pos_sigma > 0:
            pos[:2] += self.agent_pos_sigma * n
        return pos
