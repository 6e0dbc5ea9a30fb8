"""Parametric asset models: a category and a size become parts, links, joints and receptacle surfaces.

An :class:`AssetModel` is plain data in the asset's own frame: origin at the centre of its footprint on the floor
(or at the bottom centre for small objects), x to the right, y to the back, z up; the *front* (doors, drawer
fronts, the side a person uses) faces -y. Builders live in ``furniture.py`` (carriers and decoration) and
``objects.py`` (carried objects) and register themselves with :func:`builder`. ``scene.py`` turns models into MJCF
bodies: visual parts of one link and one colour are fused into a single mesh geom (software GL pays per geom,
REFERENCE.md section 2); collision parts stay primitives (MuJoCo collides meshes as convex hulls, which would fill
a bowl or a fridge), rendered in a hidden group.

This module may import numpy and trimesh only; it knows nothing of MuJoCo.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import trimesh

from ..vocabulary import CATEGORIES, category

SHAPES = ("box", "cylinder", "sphere", "capsule", "ellipsoid", "mesh")


@dataclass(frozen=True)
class Part:
    """One solid piece of a link.

    shape/size follow MuJoCo: box (hx, hy, hz) half-extents; cylinder and capsule (radius, half-length along z);
    sphere (radius,); ellipsoid (rx, ry, rz); mesh uses ``mesh`` (vertices in the part frame) and ignores size.
    pos (m) and euler_deg (xyz, degrees) place the part in its link frame.
    visual: drawn (and segmented). collide: takes part in contacts; keep collision parts primitive.
    """

    shape: str
    size: tuple[float, ...] = ()
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    euler_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)
    mesh: trimesh.Trimesh | None = None
    visual: bool = True
    collide: bool = True

    def __post_init__(self):
        if self.shape not in SHAPES:
            raise ValueError(f"unknown part shape '{self.shape}'")
        if self.shape == "mesh" and self.mesh is None:
            raise ValueError("mesh part needs a mesh")

    def to_trimesh(self) -> trimesh.Trimesh:
        """The part as a triangle mesh in its link frame (for fusing visual geometry)."""
        s = self.size
        if self.shape == "box":
            m = trimesh.creation.box(extents=[2 * s[0], 2 * s[1], 2 * s[2]])
        elif self.shape == "cylinder":
            m = trimesh.creation.cylinder(radius=s[0], height=2 * s[1], sections=24)
        elif self.shape == "capsule":
            m = trimesh.creation.capsule(radius=s[0], height=2 * s[1], count=[12, 12])
        elif self.shape == "sphere":
            m = trimesh.creation.icosphere(subdivisions=2, radius=s[0])
        elif self.shape == "ellipsoid":
            m = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
            m.apply_scale(s)
        else:
            m = self.mesh.copy()
        m.apply_transform(self.transform())
        return m

    def transform(self) -> np.ndarray:
        t = trimesh.transformations.euler_matrix(*np.radians(self.euler_deg), axes="sxyz")
        t[:3, 3] = self.pos
        return t

    def quat(self) -> list[float]:
        """MuJoCo quaternion (w, x, y, z) of the part's rotation."""
        return list(trimesh.transformations.quaternion_from_euler(*np.radians(self.euler_deg), axes="sxyz"))


@dataclass(frozen=True)
class Joint:
    """A hinge (radians) or slide (metres) joint at ``pos`` in the link frame. Closed is 0, open is ``open``."""

    kind: str
    axis: tuple[float, float, float]
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    open: float = 1.5

    @property
    def range(self) -> tuple[float, float]:
        return (min(0.0, self.open), max(0.0, self.open))


@dataclass(frozen=True)
class Surface:
    """A place where objects rest: a rectangle at height center[2] in the link frame.

    kind: ``on`` (open top), ``in`` (inside a compartment, needs the openable open) or ``basin`` (a hollow).
    half_extent_m: usable (hx, hy) of the rectangle; clearance_m: tallest object that fits above it.
    """

    name: str
    kind: str
    center: tuple[float, float, float]
    half_extent_m: tuple[float, float]
    clearance_m: float = 1.0


@dataclass
class Link:
    """A rigid piece of an asset: the base, or a door / drawer / lid on a joint. pos is in the base frame."""

    name: str
    parts: list[Part]
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    joint: Joint | None = None
    surfaces: list[Surface] = field(default_factory=list)


@dataclass
class AssetModel:
    """A built asset: ``links[0]`` is the base; size_m are the outer extents (x, y, z) it fits in."""

    category: str
    size_m: tuple[float, float, float]
    links: list[Link]

    @property
    def base(self) -> Link:
        return self.links[0]

    def surfaces(self) -> list[tuple[Link, Surface]]:
        return [(link, s) for link in self.links for s in link.surfaces]


Builder = Callable[[tuple[float, float, float]], AssetModel]
_BUILDERS: dict[str, Builder] = {}


def builder(*names: str):
    """Register a builder ``fn(size_m) -> AssetModel`` for one or more categories."""

    def deco(fn: Builder) -> Builder:
        for n in names:
            if n not in CATEGORIES:
                raise KeyError(f"builder for unknown category '{n}'")
            _BUILDERS[n] = fn
        return fn

    return deco


def build(category_name: str, size_m=None) -> AssetModel:
    """Build the asset of ``category_name`` at ``size_m`` (x, y, z metres; the category default if None)."""
    info = category(category_name)
    _load_builders()
    if category_name not in _BUILDERS:
        raise KeyError(f"no asset builder for category '{category_name}'")
    size = tuple(float(v) for v in (size_m if size_m is not None else info.size_m))
    model = _BUILDERS[category_name](size)
    model.category = category_name
    return model


def has_builder(category_name: str) -> bool:
    _load_builders()
    return category_name in _BUILDERS


def _load_builders() -> None:
    from . import furniture, objects  # noqa: F401  (registration side effect)


# ---- helpers shared by builders ---------------------------------------------------------------------------------


def box(center, half, rgba, *, visual=True, collide=True, euler_deg=(0.0, 0.0, 0.0)) -> Part:
    """A box part from its centre and half-extents."""
    return Part("box", tuple(half), tuple(center), tuple(euler_deg), tuple(rgba), visual=visual, collide=collide)


def cyl(center, radius, half_h, rgba, *, visual=True, collide=True, euler_deg=(0.0, 0.0, 0.0)) -> Part:
    """A cylinder part (axis along z before ``euler_deg``)."""
    return Part("cylinder", (radius, half_h), tuple(center), tuple(euler_deg), tuple(rgba), visual=visual,
                collide=collide)


def mesh_part(mesh: trimesh.Trimesh, rgba, *, collide=False) -> Part:
    """A visual mesh part (vertices already in the link frame)."""
    return Part("mesh", (), rgba=tuple(rgba), mesh=mesh, collide=collide)


def hollow_cylinder(radius, height, wall, bottom, rgba, *, segments=8, z0=0.0) -> list[Part]:
    """Collision-only primitives of an open-topped round container: a bottom disc and ``segments`` wall boxes."""
    parts = [cyl((0, 0, z0 + bottom / 2), radius, bottom / 2, rgba, visual=False)]
    seg_half = radius * np.tan(np.pi / segments) + wall / 2
    for k in range(segments):
        a = 2 * np.pi * k / segments
        r = radius - wall / 2
        parts.append(box((r * np.cos(a), r * np.sin(a), z0 + height / 2), (wall / 2, seg_half, height / 2), rgba,
                         visual=False, euler_deg=(0, 0, np.degrees(a))))
    return parts


def lathe(profile: list[tuple[float, float]], rgba, *, sections=24, collide=False) -> Part:
    """A visual solid of revolution about z from (radius, z) profile points (a bowl, a vase, a cup)."""
    m = trimesh.creation.revolve(np.asarray(profile, dtype=float), sections=sections)
    return mesh_part(m, rgba, collide=collide)
