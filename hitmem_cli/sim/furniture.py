"""Builders for carriers (furniture and appliances) and decoration. See ``assets.py`` for frame conventions."""

from __future__ import annotations

from .assets import AssetModel, Joint, Link, Surface, box, builder

WOOD = (0.55, 0.38, 0.22, 1.0)
WHITE = (0.92, 0.92, 0.9, 1.0)
STEEL = (0.6, 0.62, 0.65, 1.0)


@builder("DiningTable")
def dining_table(size):
    w, d, h = size
    top = 0.04
    leg = 0.03
    parts = [box((0, 0, h - top / 2), (w / 2, d / 2, top / 2), WOOD)]
    for sx in (-1, 1):
        for sy in (-1, 1):
            parts.append(box((sx * (w / 2 - 0.08), sy * (d / 2 - 0.08), (h - top) / 2), (leg, leg, (h - top) / 2),
                             WOOD))
    surf = Surface("top", "on", (0, 0, h), (w / 2 - 0.05, d / 2 - 0.05))
    return AssetModel("DiningTable", size, [Link("base", parts, surfaces=[surf])])


@builder("Cabinet")
def cabinet(size):
    w, d, h = size
    t = 0.02
    parts = [
        box((0, 0, t / 2), (w / 2, d / 2, t / 2), WOOD),  # bottom
        box((0, 0, h - t / 2), (w / 2, d / 2, t / 2), WOOD),  # top
        box((-w / 2 + t / 2, 0, h / 2), (t / 2, d / 2, h / 2), WOOD),
        box((w / 2 - t / 2, 0, h / 2), (t / 2, d / 2, h / 2), WOOD),
        box((0, d / 2 - t / 2, h / 2), (w / 2, t / 2, h / 2), WOOD),  # back
    ]
    door = Link("door", [box((w / 2 - t / 2, 0, 0), (w / 2 - t / 2, t / 2, h / 2 - t), WHITE),
                         box((w - 0.07, -0.03, 0), (0.01, 0.02, 0.08), STEEL)],
                pos=(-w / 2, -d / 2 - t / 2, h / 2), joint=Joint("hinge", (0, 0, 1), open=-1.6))
    inside = Surface("inside", "in", (0, 0, t), (w / 2 - 2 * t, d / 2 - 2 * t), clearance_m=h - 3 * t)
    return AssetModel("Cabinet", size, [Link("base", parts, surfaces=[inside]), door])
