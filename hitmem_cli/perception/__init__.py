"""Perception: where ground truth stops.

Its job: turn each rendered ego ``Frame`` (RGB-D, intrinsics, camera pose, clock, and the segmentation pass that
stands in for Grounded-SAM) into a ``Percept``: object ``Detection``s (bool mask, bbox, voxel-downsampled
world-frame points, centroid, perceived label, detector score, label embedding) and ``AgentSighting``s of the
external agent (ground point, tick), under a seeded, documented noise model (``NoiseConfig``).

What it may import: numpy (and open3d / scipy if ever needed), the text encoder (``embeddings``: offline
MiniLM through sentence-transformers), and the vocabulary in ``hitmem_cli.vocabulary``
(category names, natural labels, look-alike pairs). It reads the segmentation image only to cut masks; nothing
that leaves perception carries a simulator id (no instance index, no object id: ``Detection`` has no id field and
masks are bool), so memories must associate observations geometrically and semantically.

Shared semantics for the memory layer: ``THETA_SEM`` and ``CARRIER_PROMPT`` (the carrier test, calibrated for
MiniLM in ``embeddings``), ``label_text`` (the phrase a detection's label is embedded as) and
``class_affinity_prompt``.
"""

from .embeddings import (
    CARRIER_PROMPT,
    THETA_SEM,
    MiniLMEncoder,
    TextEncoder,
    class_affinity_prompt,
    get_encoder,
    label_text,
)
from .noise import NoiseConfig
from .observer import Observer
from .types import AgentSighting, Detection, Frame, Percept

__all__ = [
    "AgentSighting",
    "CARRIER_PROMPT",
    "Detection",
    "Frame",
    "MiniLMEncoder",
    "NoiseConfig",
    "Observer",
    "Percept",
    "THETA_SEM",
    "TextEncoder",
    "class_affinity_prompt",
    "get_encoder",
    "label_text",
]
