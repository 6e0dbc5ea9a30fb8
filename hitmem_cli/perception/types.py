"""The data perception hands on: frames in, detections and external-agent sightings out.

``Frame`` is what a robot's sensors give (images, intrinsics, camera pose, clock) plus the segmentation pass that
stands in for Grounded-SAM (instance masks with a category label each). ``Detection`` and ``AgentSighting`` are
what leaves perception: masks, boxes, world-frame points, perceived labels and embeddings, never a simulator id.
Array shapes and frames are given per field; units are metres and world coordinates unless said otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Frame:
    """One ego observation.

    depth: (H, W) float32 z-depth in metres (0 = no hit); seg: (H, W) int32 instance index (-1 background), valid
    for this frame only; labels[k]: the detector's category for instance k (CamelCase, e.g. "SaltShaker");
    intrinsics: 3x3 K; cam_pos (3,) and cam_rot (3, 3) camera-to-world (camera looks along its -z, y up);
    tick: the shared clock.
    """

    rgb: np.ndarray | None
    depth: np.ndarray
    seg: np.ndarray
    labels: tuple[str, ...]
    intrinsics: np.ndarray
    cam_pos: np.ndarray
    cam_rot: np.ndarray
    tick: int

    @classmethod
    def from_observation(cls, obs) -> Frame:
        """From a ``sim.env.Observation`` (or anything with the same fields)."""
        return cls(obs.rgb, obs.depth, obs.seg, obs.labels, obs.intrinsics, obs.cam_pos, obs.cam_rot, obs.tick)


@dataclass(frozen=True)
class Detection:
    """One perceived object instance in one frame.

    mask: (H, W) bool; bbox: (u0, v0, u1, v1) pixel box, u1/v1 exclusive; points: (N, 3) float64 world-frame
    points, voxel-downsampled; centroid: (3,) mean of points; label: the perceived category (may be confused with a
    look-alike); score: detector confidence in [0, 1]; embedding: (D,) float32 unit vector (the text embedding
    of the perceived label plus a small seeded perturbation); pixels: mask size; distance_m: depth of the mask
    median; tick: the frame's clock; raw_points: how many of the mask's pixels back-projected to a valid 3-D point
    before downsampling (None for synthetic detections: then ``raw_count`` is ``len(points)``).
    """

    label: str
    score: float
    mask: np.ndarray
    bbox: tuple[int, int, int, int]
    points: np.ndarray
    centroid: np.ndarray
    embedding: np.ndarray
    pixels: int
    distance_m: float
    tick: int
    raw_points: int | None = None

    @property
    def raw_count(self) -> int:
        """Valid back-projected points before voxel downsampling (what ConceptGraphs' point floor counts)."""
        return len(self.points) if self.raw_points is None else int(self.raw_points)


@dataclass(frozen=True)
class AgentSighting:
    """The external agent (a person) seen in a frame: position (3,) of its ground contact point, world frame."""

    position: np.ndarray
    tick: int


@dataclass(frozen=True)
class Percept:
    """Everything perception made of one frame, with the frame's geometry: ``depth`` (H, W) float32 z-depth in
    metres (0 = no hit) and ``intrinsics`` (3x3 K), so a memory can tell
    what it should see from here (visibility tests, free space). The depth image is the sensor's (the depth noise
    of ``NoiseConfig`` applies to the detections' points). Either may be None (synthetic percepts)."""

    tick: int
    cam_pos: np.ndarray
    cam_rot: np.ndarray
    detections: tuple[Detection, ...]
    agents: tuple[AgentSighting, ...]
    depth: np.ndarray | None = None
    intrinsics: np.ndarray | None = None
