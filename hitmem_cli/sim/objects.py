"""Builders for carried objects. See ``assets.py`` for frame conventions (origin at the bottom centre)."""

from __future__ import annotations

from .assets import AssetModel, Link, Part, Surface, builder, hollow_cylinder, lathe

RED = (0.8, 0.1, 0.1, 1.0)
CERAMIC = (0.9, 0.88, 0.8, 1.0)


@builder("Apple")
def apple(size):
    r = size[0] / 2
    parts = [Part("ellipsoid", (r, r, size[2] / 2), (0, 0, size[2] / 2), rgba=RED),
             Part("cylinder", (0.004, 0.01), (0, 0, size[2] + 0.005), rgba=(0.35, 0.2, 0.1, 1), collide=False)]
    return AssetModel("Apple", size, [Link("base", parts)])


@builder("Bowl")
def bowl(size):
    r, h = size[0] / 2, size[2]
    vis = lathe([(0, 0), (r * 0.55, 0), (r, h), (r - 0.006, h), (r * 0.5, 0.008), (0, 0.008)], CERAMIC)
    parts = [vis] + hollow_cylinder(r * 0.8, h, 0.008, 0.008, CERAMIC)
    return AssetModel("Bowl", size, [Link("base", parts, surfaces=[Surface("basin", "basin", (0, 0, 0.008),
                                                                           (r * 0.45, r * 0.45), h)])])
