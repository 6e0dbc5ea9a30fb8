"""Builders for carriers (furniture and appliances) and decoration. See ``assets.py`` for frame conventions.

Every builder scales its design to the outer extents ``(w, d, h)`` it is given and stays inside x in [-w/2, w/2],
y in [-d/2, d/2], z in [0, h] (handles may stand up to 4 cm proud of the front, -y), except the wall-hung
decoration in :data:`WALL_HUNG`, whose panel is built at hanging height. Each receptacle surface lies on the top
face of a collision primitive; hollows (fridge, cabinet, basins, bins) are built from separate wall slabs so they
stay hollow in collision. Doors are overlay panels in front of their carcass, hinged on their outer front edge;
drawers slide out along -y and carry their own "in" surface.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .assets import AssetModel, Joint, Link, Part, Surface, box, builder, cyl, hollow_cylinder, mesh_part

WOOD = (0.55, 0.38, 0.22, 1.0)
DARK_WOOD = (0.33, 0.22, 0.14, 1.0)
LIGHT_WOOD = (0.78, 0.64, 0.46, 1.0)
WHITE = (0.92, 0.92, 0.9, 1.0)
OFF_WHITE = (0.86, 0.86, 0.84, 1.0)
CERAMIC = (0.96, 0.96, 0.95, 1.0)
STEEL = (0.6, 0.62, 0.65, 1.0)
BLACK = (0.06, 0.06, 0.07, 1.0)
DARK = (0.24, 0.24, 0.26, 1.0)
GLASS = (0.78, 0.85, 0.9, 1.0)
STONE = (0.72, 0.7, 0.66, 1.0)
FABRIC = (0.33, 0.4, 0.48, 1.0)
CUSHION = (0.41, 0.49, 0.58, 1.0)
ACCENT = (0.82, 0.6, 0.22, 1.0)
LINEN = (0.93, 0.91, 0.86, 1.0)
BLANKET = (0.45, 0.55, 0.66, 1.0)
WICKER = (0.72, 0.58, 0.38, 1.0)
WICKER_DARK = (0.58, 0.45, 0.28, 1.0)
TERRACOTTA = (0.72, 0.38, 0.24, 1.0)
SOIL = (0.25, 0.17, 0.11, 1.0)
LEAF = (0.2, 0.5, 0.22, 1.0)
LEAF_DARK = (0.13, 0.38, 0.16, 1.0)
WARM = (1.0, 0.93, 0.7, 1.0)
SCREEN = (0.08, 0.09, 0.12, 1.0)
SKY = (0.55, 0.72, 0.88, 1.0)
MIRROR = (0.82, 0.86, 0.9, 1.0)

SWING = 1.75  # door opening (100 deg): a little past square so the leaf clears the opening
MARGIN = 0.04  # kept free between a surface's usable rectangle and the edge of its support
WALL_HUNG = {"Painting": 1.5, "Mirror": 1.4}  # panel centre heights (m) of decoration built hanging on a wall


# ---- shared pieces ------------------------------------------------------------------------------------------


def _slab(x0, x1, y0, y1, z0, z1, rgba, **kw) -> Part:
    """A box from its bounds: furniture is easiest to lay out as min/max corners."""
    centre = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
    return box(centre, ((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2), rgba, **kw)


def _surf(name, kind, x0, x1, y0, y1, z, clearance=1.0, margin=MARGIN) -> Surface:
    """The support rectangle [x0, x1] x [y0, y1] at height z shrunk by ``margin`` (a narrow bar keeps 1 cm)."""
    hx = max((x1 - x0) / 2 - margin, min(0.01, (x1 - x0) / 2))
    hy = max((y1 - y0) / 2 - margin, min(0.01, (y1 - y0) / 2))
    return Surface(name, kind, (float(x0 + x1) / 2, float(y0 + y1) / 2, float(z)), (float(hx), float(hy)),
                   float(clearance))


def _one(category, size, parts, surfaces=()) -> AssetModel:
    return AssetModel(category, size, [Link("base", parts, surfaces=list(surfaces))])


def _legs(x, y, z1, half, rgba, round_=False) -> list[Part]:
    """Four legs at (+-x, +-y) from the floor up to z1."""
    corners = [(sx * x, sy * y, z1 / 2) for sx in (-1, 1) for sy in (-1, 1)]
    if round_:
        return [cyl(c, half, z1 / 2, rgba) for c in corners]
    return [box(c, (half, half, z1 / 2), rgba) for c in corners]


def _handle(x, z, y_face, rgba, length=0.12, vertical=True) -> list[Part]:
    """A bar on two standoffs, 3 cm proud of a front face at y_face (visual only)."""
    hl = length / 2
    bar = (0.007, 0.007, hl) if vertical else (hl, 0.007, 0.007)
    ox, oz = (0.0, hl - 0.01) if vertical else (hl - 0.01, 0.0)
    parts = [box((x, y_face - 0.025, z), bar, rgba, collide=False)]
    for s in (-1, 1):
        parts.append(box((x + s * ox, y_face - 0.01, z + s * oz), (0.005, 0.01, 0.005), rgba, collide=False))
    return parts


def _knob(x, z, y_face, rgba, r=0.015) -> Part:
    return cyl((x, y_face - 0.012, z), r, 0.012, rgba, collide=False, euler_deg=(90, 0, 0))


def _carcass(x0, x1, y0, y1, z0, z1, t, rgba, bottom=None) -> list[Part]:
    """An open-fronted box of separate bottom, top, side and back panels (hollow in collision)."""
    zb = z0 + (bottom or t)
    return [_slab(x0, x1, y0, y1, z0, zb, rgba), _slab(x0, x1, y0, y1, z1 - t, z1, rgba),
            _slab(x0, x0 + t, y0, y1, zb, z1 - t, rgba), _slab(x1 - t, x1, y0, y1, zb, z1 - t, rgba),
            _slab(x0 + t, x1 - t, y1 - t, y1, zb, z1 - t, rgba)]


def _fronts(x0, x1, z0, z1, y0, cols, rgba, handle_rgba, *, rows=1, doors=False, t=0.018, gap=0.006):
    """A grid of fixed (visual) drawer or door fronts in y [y0, y0 + t], for furniture that does not open."""
    parts = []
    cw, rh = (x1 - x0) / cols, (z1 - z0) / rows
    for i in range(cols):
        for j in range(rows):
            a, b = x0 + i * cw + gap / 2, x0 + (i + 1) * cw - gap / 2
            c, e = z0 + j * rh + gap / 2, z0 + (j + 1) * rh - gap / 2
            parts.append(_slab(a, b, y0, y0 + t, c, e, rgba, collide=False))
            if doors:  # vertical handles high up, by the meeting edges
                hx = b - 0.04 if i % 2 == 0 else a + 0.04
                parts += _handle(hx, e - 0.1, y0, handle_rgba, min(0.12, (e - c) / 2))
            else:
                length = min(0.14, (b - a) / 2)
                parts += _handle((a + b) / 2, (c + e) / 2, y0, handle_rgba, length, vertical=False)
    return parts


def _door(name, x0, x1, z0, z1, y0, t, rgba, handle_rgba=STEEL, *, hinge="left", handle_z=None,
          handle_len=0.12) -> Link:
    """An overlay door over x [x0, x1], z [z0, z1] in y [y0, y0 + t], hinged on its outer front edge.

    The link origin sits on the hinge line; the door swings out towards -y (closed 0, open +-SWING).
    """
    wd, s = x1 - x0, (1 if hinge == "left" else -1)
    zc, hz = (z0 + z1) / 2, (z1 - z0) / 2
    # the collision panel stops 1.5 mm short of the free edge so a pair of doors never rubs
    parts = [box((s * wd / 2, t / 2, zc), (wd / 2, t / 2, hz), rgba, collide=False),
             box((s * (wd / 2 - 0.00075), t / 2, zc), (wd / 2 - 0.00075, t / 2, hz), rgba, visual=False)]
    parts += _handle(s * (wd - 0.045), zc if handle_z is None else handle_z, 0.0, handle_rgba, handle_len)
    joint = Joint("hinge", (0, 0, 1), open=-s * SWING)
    return Link(name, parts, pos=(x0 if s == 1 else x1, y0, 0.0), joint=joint)


def _drawer(name, front, inner, y0, depth, tf, rgba, box_rgba=LIGHT_WOOD, handle_rgba=STEEL) -> Link:
    """A drawer: a front panel ``front`` (x0, x1, z0, z1) in y [y0, y0 + tf] and an open box ``depth`` deep
    filling ``inner`` (x0, x1, z0, z1) behind it. It slides out along -y carrying its "in" surface."""
    fx0, fx1, fz0, fz1 = front
    ix0, ix1, iz0, iz1 = inner
    wt = 0.012
    yb0, yb1 = y0 + tf, y0 + tf + depth
    zf = iz0 + wt  # drawer floor top
    parts = [_slab(fx0, fx1, y0, yb0, fz0, fz1, rgba), _slab(ix0, ix1, yb0, yb1, iz0, zf, box_rgba),
             _slab(ix0, ix0 + wt, yb0, yb1, zf, iz1, box_rgba),
             _slab(ix1 - wt, ix1, yb0, yb1, zf, iz1, box_rgba),
             _slab(ix0 + wt, ix1 - wt, yb1 - wt, yb1, zf, iz1, box_rgba)]
    length = min(0.16, (fx1 - fx0) / 2)
    parts += _handle((fx0 + fx1) / 2, (fz0 + fz1) / 2, y0, handle_rgba, length, vertical=False)
    surf = _surf(name, "in", ix0 + wt, ix1 - wt, yb0, yb1 - wt, zf, clearance=iz1 - zf)
    return Link(name, parts, joint=Joint("slide", (0, -1, 0), open=round(0.8 * depth, 3)), surfaces=[surf])


def _shell(profile, ax, ay, rgba, *, p=2.0, center=(0.0, 0.0), sections=48) -> Part:
    """A smooth visual solid of revolution squashed onto a rounded outline (basins, tubs, bowls, pots).

    profile: (inset, z) points, inset = metres in from the outline |x/ax|^p + |y/ay|^p = 1 (p=2 an ellipse,
    larger p a rounded rectangle), ordered outward along the bottom, up the outside, back in and down inside.
    """
    big = max(ax, ay)
    m = trimesh.creation.revolve(np.array([(big - u, z) for u, z in profile], dtype=float), sections=sections)
    v = np.array(m.vertices)
    inset = big - np.hypot(v[:, 0], v[:, 1])
    ang = np.arctan2(v[:, 1], v[:, 0])
    c, s = np.cos(ang), np.sin(ang)
    v[:, 0] = np.maximum(ax - inset, 0) * np.sign(c) * np.abs(c) ** (2 / p) + center[0]
    v[:, 1] = np.maximum(ay - inset, 0) * np.sign(s) * np.abs(s) ** (2 / p) + center[1]
    return mesh_part(trimesh.Trimesh(v, m.faces, process=False), rgba)


def _top(size, rgba, thickness):
    """A full-footprint top slab and its "top" surface."""
    w, d, h = size
    slab = _slab(-w / 2, w / 2, -d / 2, d / 2, h - thickness, h, rgba)
    return slab, _surf("top", "on", -w / 2, w / 2, -d / 2, d / 2, h)


def _table(size, *, top_t, leg, inset, rgba, leg_rgba, apron=0.0, shelf_z=None):
    """A top on four legs, an optional apron frame under the top and an optional lower shelf."""
    w, d, h = size
    lx, ly = w / 2 - inset - leg, d / 2 - inset - leg
    top, surf = _top(size, rgba, top_t)
    parts, surfs = [top] + _legs(lx, ly, h - top_t, leg, leg_rgba), [surf]
    if apron:
        z0, z1 = h - top_t - apron, h - top_t
        for s in (-1, 1):
            parts += [_slab(-lx, lx, s * ly - 0.01, s * ly + 0.01, z0, z1, leg_rgba, collide=False),
                      _slab(s * lx - 0.01, s * lx + 0.01, -ly, ly, z0, z1, leg_rgba, collide=False)]
    if shelf_z:
        parts.append(_slab(-lx - leg, lx + leg, -ly - leg, ly + leg, shelf_z - 0.02, shelf_z, rgba))
        surfs.append(_surf("shelf", "on", -lx + leg, lx - leg, -ly + leg, ly - leg, shelf_z,
                           clearance=h - top_t - apron - shelf_z))
    return parts, surfs


# ---- tables and storage -------------------------------------------------------------------------------------


@builder("DiningTable")
def dining_table(size):
    parts, surfs = _table(size, top_t=0.04, leg=0.03, inset=0.05, rgba=WOOD, leg_rgba=WOOD, apron=0.08)
    return _one("DiningTable", size, parts, surfs)


@builder("CoffeeTable")
def coffee_table(size):
    parts, surfs = _table(size, top_t=0.04, leg=0.025, inset=0.03, rgba=WOOD, leg_rgba=DARK_WOOD,
                          shelf_z=0.12)
    return _one("CoffeeTable", size, parts, surfs)


@builder("SideTable")
def side_table(size):
    """A night table: a (fixed) drawer in the apron under the top and a lower shelf."""
    w, d, h = size
    ap = 0.13
    parts, surfs = _table(size, top_t=0.03, leg=0.02, inset=0.02, rgba=WOOD, leg_rgba=WOOD, apron=ap,
                          shelf_z=0.15)
    x, y, z0, z1 = w / 2 - 0.06, d / 2 - 0.04, h - 0.03 - ap, h - 0.03  # between the legs; y: apron rail line
    parts += [_slab(-x, x, -y - 0.022, -y - 0.01, z0 + 0.01, z1 - 0.01, LIGHT_WOOD, collide=False),
              _knob(0, (z0 + z1) / 2, -y - 0.022, STEEL)]
    return _one("SideTable", size, parts, surfs)


@builder("Desk")
def desk(size):
    """A top on a side panel (left) and a drawer pedestal (right), with a modesty panel at the back."""
    w, d, h = size
    zt, pw, yf = h - 0.03, min(0.42, 0.33 * w), -d / 2 + 0.03  # under the top, pedestal width, body front
    top, surf = _top(size, WOOD, 0.03)
    parts = [top, _slab(w / 2 - pw, w / 2 - 0.01, yf, d / 2 - 0.02, 0, zt, WHITE),
             _slab(-w / 2 + 0.01, -w / 2 + 0.04, yf, d / 2 - 0.02, 0, zt, WHITE),
             _slab(-w / 2 + 0.04, w / 2 - pw, d / 2 - 0.05, d / 2 - 0.03, zt - 0.35, zt, WHITE)]
    parts += _fronts(w / 2 - pw, w / 2 - 0.01, 0.04, zt - 0.005, yf - 0.018, 1, WOOD, STEEL, rows=3)
    return _one("Desk", size, parts, [surf])


@builder("Dresser")
def dresser(size):
    w, d, h = size
    zt, yf = h - 0.03, -d / 2 + 0.02
    top, surf = _top(size, WOOD, 0.03)
    parts = [top, _slab(-w / 2 + 0.01, w / 2 - 0.01, yf, d / 2, 0, zt, DARK_WOOD)]
    rows, cols = max(2, round((zt - 0.08) / 0.22)), (2 if w > 0.9 else 1)
    parts += _fronts(-w / 2 + 0.01, w / 2 - 0.01, 0.08, zt, yf - 0.018, cols, WOOD, STEEL, rows=rows)
    return _one("Dresser", size, parts, [surf])


@builder("TVStand")
def tv_stand(size):
    """A low, long unit on feet: an open middle bay (its own "shelf" surface) between two closed side bays."""
    w, d, h = size
    t, zf, yf, xm = 0.02, 0.06, -d / 2 + 0.02, w / 6  # panels, feet, carcass front, divider x
    parts = _legs(w / 2 - 0.06, d / 2 - 0.06, zf, 0.02, BLACK, round_=True)
    parts += _carcass(-w / 2, w / 2, yf, d / 2, zf, h, t, DARK_WOOD)
    parts += [_slab(s * xm - t / 2, s * xm + t / 2, yf, d / 2 - t, zf + t, h - t, DARK_WOOD) for s in (-1, 1)]
    for a, b in ((-w / 2, -xm - t / 2), (xm + t / 2, w / 2)):  # side bays behind fixed flaps
        parts.append(_slab(a, b, yf - 0.018, yf, zf, h, WHITE, visual=False))
        parts += _fronts(a, b, zf, h, yf - 0.018, 1, WHITE, STEEL)
    surfs = [_surf("top", "on", -w / 2, w / 2, -d / 2, d / 2, h),
             _surf("shelf", "on", -xm + t / 2, xm - t / 2, yf, d / 2 - t, zf + t, clearance=h - 2 * t - zf)]
    return _one("TVStand", size, parts, surfs)


@builder("Shelf")
def shelf(size):
    """An open bookcase: boards shelf_0 (bottom) .. shelf_{n-1} (the top board), evenly spaced."""
    w, d, h = size
    t, zb, yb = 0.025, 0.08, d / 2 - 0.01  # board thickness, bottom board top, back panel front
    n = max(2, round(h / 0.4))
    parts = [_slab(-w / 2, -w / 2 + t, -d / 2, d / 2, 0, h, WOOD), _slab(w / 2 - t, w / 2, -d / 2, d / 2, 0, h, WOOD),
             _slab(-w / 2 + t, w / 2 - t, yb, d / 2, 0, h, DARK_WOOD),
             _slab(-w / 2 + t, w / 2 - t, -d / 2, yb, 0, zb - t, WOOD)]  # plinth
    levels = [zb + k * (h - zb) / (n - 1) for k in range(n)]
    surfs = []
    for k, z in enumerate(levels):
        parts.append(_slab(-w / 2 + t, w / 2 - t, -d / 2, yb, z - t, z, WOOD))
        clear = levels[k + 1] - t - z if k + 1 < n else 0.5
        surfs.append(_surf(f"shelf_{k}", "on", -w / 2 + t, w / 2 - t, -d / 2, yb, z, clearance=clear))
    return _one("Shelf", size, parts, surfs)


@builder("Cabinet")
def cabinet(size):
    """A base cabinet on a plinth with a middle shelf (when tall enough) and one or two doors."""
    w, d, h = size
    t, td, toe = 0.018, 0.02, 0.08
    y0 = -d / 2 + td  # carcass front; the doors close it
    parts = _carcass(-w / 2, w / 2, y0, d / 2, toe, h, t, WOOD)
    parts.append(_slab(-w / 2 + 0.02, w / 2 - 0.02, y0 + 0.04, d / 2, 0, toe, DARK))  # recessed plinth
    zf, top = toe + t, h - t
    ix = (-w / 2 + t, w / 2 - t, y0, d / 2 - t)
    surfs = [_surf("inside", "in", *ix, zf, clearance=top - zf)]
    if top - zf > 0.45:
        zs = round((zf + top) / 2, 3)
        parts.append(_slab(*ix, zs - t, zs, WOOD))
        surfs = [_surf("inside", "in", *ix, zf, clearance=zs - t - zf),
                 _surf("shelf", "in", *ix, zs, clearance=top - zs)]
    hz = h - 0.12
    if w >= 0.6:  # a pair meeting at x=0 (visual leaves overlap 1 mm so no light shows between them)
        doors = [_door("door_left", -w / 2, 0.0005, toe, h, -d / 2, td, WHITE, handle_z=hz),
                 _door("door_right", -0.0005, w / 2, toe, h, -d / 2, td, WHITE, hinge="right", handle_z=hz)]
    else:
        doors = [_door("door", -w / 2, w / 2, toe, h, -d / 2, td, WHITE, handle_z=hz)]
    return AssetModel("Cabinet", size, [Link("base", parts, surfaces=surfs), *doors])


@builder("Drawer")
def drawer(size):
    """A small chest of working drawers, drawer_0 at the top; each drawer link carries its own surface."""
    w, d, h = size
    t, tf, zb = 0.018, 0.02, 0.06
    y0 = -d / 2 + tf
    links = [Link("base", _carcass(-w / 2, w / 2, y0, d / 2, 0, h, t, WOOD, bottom=zb))]
    n = max(1, round((h - zb - t) / 0.25))
    band = (h - t - zb) / n
    for k in range(n):
        z1 = h - t - k * band
        z0 = z1 - band
        # the fronts cover the whole face: the top one over the top panel, the bottom one over the plinth
        fz0, fz1 = (0.01 if k == n - 1 else z0) + 0.002, (h if k == 0 else z1) - 0.002
        front = (-w / 2 + 0.003, w / 2 - 0.003, fz0, fz1)
        inner = (-w / 2 + t + 0.004, w / 2 - t - 0.004, z0 + 0.004, z1 - 0.02)
        links.append(_drawer(f"drawer_{k}", front, inner, -d / 2, d / 2 - t - 0.01 - y0, tf, WHITE))
    return AssetModel("Drawer", size, links)


# ---- kitchen ------------------------------------------------------------------------------------------------


def _kitchen_unit(w, d, toe=0.1):
    """Front y of a kitchen base unit's carcass (the worktop overhangs it by 3 cm) and its recessed toe kick."""
    yf = -d / 2 + 0.03
    return yf, [_slab(-w / 2, w / 2, yf + 0.06, d / 2, 0, toe, DARK)]


@builder("CounterTop")
def counter_top(size):
    """Base units under a stone worktop: a row of drawers over doors, one column per ~45 cm."""
    w, d, h = size
    zt, toe = h - 0.04, 0.1
    yf, parts = _kitchen_unit(w, d, toe)
    top, surf = _top(size, STONE, 0.04)
    cols = max(1, round(w / 0.45))
    parts += [top, _slab(-w / 2, w / 2, yf, d / 2, toe, zt, DARK)]
    parts += _fronts(-w / 2, w / 2, zt - 0.16, zt, yf - 0.018, cols, WHITE, STEEL)
    parts += _fronts(-w / 2, w / 2, toe, zt - 0.16, yf - 0.018, cols, WHITE, STEEL, doors=True)
    return _one("CounterTop", size, parts, [surf])


@builder("Sink")
def sink(size):
    """A base unit with a steel basin sunk into its worktop and a faucet behind it (all below h)."""
    w, d, h = size
    hc, toe, ct = h - 0.13, 0.1, 0.04  # worktop height (leaves room for the faucet) and thickness
    bx, by = w / 2 - 0.1, (d - 0.2) / 2  # basin hole half extents
    yc = -d / 2 + 0.07 + by
    y0, y1, zb = yc - by, yc + by, hc - 0.18  # hole front / back, basin floor
    zw = hc - ct
    yf, parts = _kitchen_unit(w, d, toe)
    parts += [_slab(-w / 2, w / 2, -d / 2, y0, zw, hc, STONE), _slab(-w / 2, w / 2, y1, d / 2, zw, hc, STONE),
              _slab(-w / 2, -bx, y0, y1, zw, hc, STONE), _slab(bx, w / 2, y0, y1, zw, hc, STONE)]
    # the cabinet: solid below the basin, side and back panels around it
    zc = zb - 0.03
    parts += [_slab(-w / 2, w / 2, yf, d / 2, toe, zc, DARK), _slab(-w / 2, -w / 2 + 0.02, yf, d / 2, zc, zw, DARK),
              _slab(w / 2 - 0.02, w / 2, yf, d / 2, zc, zw, DARK),
              _slab(-w / 2 + 0.02, w / 2 - 0.02, d / 2 - 0.02, d / 2, zc, zw, DARK)]
    parts += _fronts(-w / 2, w / 2, toe, zw - 0.005, yf - 0.018, 2 if w > 0.6 else 1, WHITE, STEEL, doors=True)
    # basin: a smooth shell whose flange rests on the worktop; in collision a floor and four walls
    parts.append(_shell([(by + 0.04, zb - 0.012), (0.07, zb - 0.012), (0.035, zb + 0.03), (0.035, hc), (0, hc),
                         (0, hc + 0.004), (0.04, hc + 0.004), (0.045, zb + 0.025), (0.07, zb), (by + 0.04, zb)],
                        bx + 0.04, by + 0.04, STEEL, p=8, center=(0, yc)))
    zl = zb - 0.02
    parts += [_slab(-bx, bx, y0, y1, zl, zb, STEEL, visual=False),
              _slab(-bx - 0.02, -bx, y0, y1, zl, hc, STEEL, visual=False),
              _slab(bx, bx + 0.02, y0, y1, zl, hc, STEEL, visual=False),
              _slab(-bx, bx, y0 - 0.02, y0, zl, hc, STEEL, visual=False),
              _slab(-bx, bx, y1, y1 + 0.02, zl, hc, STEEL, visual=False),
              cyl((0, yc, zb + 0.001), 0.03, 0.001, DARK, collide=False)]  # drain
    # faucet: collar, riser, spout reaching over the basin, lever
    yt, zs = y1 + 0.055, h - 0.016
    parts += [cyl((0, yt, hc + 0.01), 0.028, 0.01, STEEL, collide=False),
              cyl((0, yt, (hc + zs) / 2), 0.016, (zs - hc) / 2, STEEL, collide=False),
              cyl((0, yt - 0.085, zs), 0.014, 0.085, STEEL, collide=False, euler_deg=(90, 0, 0)),
              cyl((0, yt - 0.16, zs - 0.025), 0.012, 0.025, STEEL, collide=False),
              box((0.035, yt, hc + 0.07), (0.025, 0.008, 0.006), STEEL, collide=False)]
    basin = _surf("basin", "basin", -bx + 0.03, bx - 0.03, y0 + 0.03, y1 - 0.03, zb, clearance=zs - 0.05 - zb)
    return _one("Sink", size, parts, [basin])


@builder("StoveBurner")
def stove_burner(size):
    """A freestanding range: oven with a window door, four knobs, a black top with four burner rings."""
    w, d, h = size
    yf, zt = -d / 2 + 0.03, h - 0.03
    parts = [_slab(-w / 2, w / 2, yf, d / 2, 0, zt, WHITE),
             _slab(-w / 2, w / 2, -d / 2, d / 2, zt, h - 0.005, BLACK, collide=False),  # glass top
             _slab(-w / 2, w / 2, -d / 2, d / 2, zt, h, BLACK, visual=False),  # pots stand on the rings' height
             _slab(-w / 2 + 0.01, w / 2 - 0.01, yf - 0.02, yf, 0.1, zt - 0.14, WHITE, collide=False),  # door
             _slab(-w / 2 + 0.08, w / 2 - 0.08, yf - 0.021, yf - 0.02, 0.2, zt - 0.24, BLACK, collide=False)]
    parts += _handle(0, zt - 0.18, yf - 0.02, STEEL, w - 0.16, vertical=False)
    parts += [_knob(-w / 2 + (i + 0.5) * w / 4, zt - 0.07, yf, DARK, 0.018) for i in range(4)]
    r = min(0.1, 0.13 * w)
    for i, (sx, sy) in enumerate(((-1, -1), (1, -1), (-1, 1), (1, 1))):
        rr, c = (r if i in (0, 3) else 0.78 * r), (sx * w / 4, sy * d * 0.22, h - 0.0025)  # two large, two small
        ring = trimesh.creation.annulus(0.6 * rr, rr, height=0.005, sections=32)
        ring.apply_translation(c)
        parts += [mesh_part(ring, DARK), cyl(c, 0.3 * rr, 0.0025, DARK, collide=False)]
    return _one("StoveBurner", size, parts, [_surf("top", "on", -w / 2, w / 2, -d / 2, d / 2, h)])


@builder("Fridge")
def fridge(size):
    """A white fridge-freezer: fresh compartment with two glass shelves below, freezer above, a door each."""
    w, d, h = size
    t, td, zb = 0.04, 0.05, 0.1  # wall, door thickness, compartment floor
    y0, zd, g = -d / 2 + td, round(0.68 * h, 3), 0.008  # carcass front, divider centre, glass thickness
    parts = _carcass(-w / 2, w / 2, y0, d / 2, 0, h, t, WHITE, bottom=zb)
    parts.append(_slab(-w / 2 + t, w / 2 - t, y0, d / 2 - t, zd - t / 2, zd + t / 2, WHITE))
    ix = (-w / 2 + t, w / 2 - t, y0 + 0.03, d / 2 - t)  # shelves stop short of the door bins
    z1, z2 = (zb + k * (zd - t / 2 - zb) / 3 for k in (1, 2))
    parts += [_slab(*ix, z - g, z, GLASS) for z in (z1, z2)]
    levels = [(zb, z1 - g), (z1, z2 - g), (z2, zd - t / 2), (zd + t / 2, h - t)]  # (floor, ceiling) per level
    surfs = [_surf(f"shelf_{k}", "in", *ix, z, clearance=c - z) for k, (z, c) in enumerate(levels)]
    doors = [_door("door", -w / 2, w / 2, 0.02, zd - 0.005, -d / 2, td, WHITE, handle_z=zd - 0.25, handle_len=0.3),
             _door("freezer_door", -w / 2, w / 2, zd + 0.005, h, -d / 2, td, WHITE, handle_z=zd + 0.12,
                   handle_len=0.2)]
    return AssetModel("Fridge", size, [Link("base", parts, surfaces=surfs), *doors])


@builder("Microwave")
def microwave(size):
    """Cavity with a turntable on the left behind a window door, control panel on the right."""
    w, d, h = size
    t, td = 0.02, 0.03
    y0, xc = -d / 2 + td, w / 2 - round(0.28 * w, 3)  # carcass front; cavity / control panel partition
    cx, cy = (-w / 2 + xc) / 2, (y0 + d / 2 - t) / 2  # cavity centre
    parts = _carcass(-w / 2, w / 2, y0, d / 2, 0, h, t, STEEL)
    parts += [_slab(xc - t, xc, y0, d / 2 - t, t, h - t, STEEL), _slab(xc, w / 2, -d / 2, y0, 0, h, BLACK),
              cyl((cx, cy, t - 0.002), 0.38 * min(xc + w / 2, d - td), 0.0025, GLASS, collide=False),
              _slab(xc + 0.02, w / 2 - 0.02, -d / 2 - 0.001, -d / 2, h - 0.08, h - 0.04, GLASS, collide=False)]
    for i in range(6):  # button grid below the display
        bx, bz = xc + (w / 2 - xc) * (0.3 + 0.4 * (i % 2)), h - 0.12 - 0.035 * (i // 2)
        parts.append(box((bx, -d / 2 - 0.001, bz), (0.012, 0.001, 0.01), DARK, collide=False))
    door = _door("door", -w / 2, xc - 0.002, 0.002, h - 0.002, -d / 2, td, STEEL, handle_len=min(0.16, 0.6 * h))
    wd = xc - 0.002 + w / 2
    door.parts.append(_slab(0.04, wd - 0.07, -0.001, 0.0, 0.04, h - 0.04, BLACK, collide=False))  # window
    surf = _surf("inside", "in", -w / 2 + t, xc - t, y0, d / 2 - t, t, clearance=h - 2 * t)
    return AssetModel("Microwave", size, [Link("base", parts, surfaces=[surf]), door])


@builder("CoffeeMachine")
def coffee_machine(size):
    """Espresso machine: tower and water tank at the back, a head over the cup bay, cups go on the drip tray."""
    w, d, h = size
    yt, zh = 0.0, h - 0.11  # tower front, head underside
    parts = [_slab(-w / 2, w / 2, -d / 2 + 0.01, d / 2, 0, 0.03, BLACK),
             _slab(-w / 2, w / 2, yt, d / 2 - 0.07, 0.03, h, BLACK),
             _slab(-w / 2 + 0.01, w / 2 - 0.01, d / 2 - 0.07, d / 2, 0.03, h - 0.03, GLASS),  # water tank
             _slab(-w / 2, w / 2, -d / 2 + 0.01, yt, zh, h, BLACK),
             _slab(-w / 2 + 0.03, w / 2 - 0.03, -d / 2 + 0.01, yt, 0.03, 0.05, STEEL),  # drip tray
             cyl((0, (-d / 2 + yt) / 2, zh - 0.015), 0.02, 0.015, STEEL, collide=False),  # spout
             _slab(-0.05, 0.05, -d / 2 + 0.009, -d / 2 + 0.01, h - 0.07, h - 0.03, GLASS, collide=False)]
    tray = _surf("tray", "on", -w / 2 + 0.03, w / 2 - 0.03, -d / 2 + 0.01, yt, 0.05, clearance=zh - 0.08,
                 margin=0.03)
    return _one("CoffeeMachine", size, parts, [tray])


# ---- seating and beds ---------------------------------------------------------------------------------------


@builder("Sofa", "ArmChair")
def sofa(size):
    """Upholstered seat: base, back, two arms, seat and back cushions (one per ~60 cm), pillows on a sofa."""
    w, d, h = size
    arm, back = min(0.2, 0.17 * w), min(0.2, 0.22 * d)
    zf, zs, za, cush = 0.06, round(0.5 * h, 3), 0.72 * h, 0.14  # feet, seat top, arm top, cushion thickness
    zc, xa = zs - cush, w / 2 - arm
    yb, ybk = d / 2 - back - 0.14, d / 2 - back  # front of the back cushions, front of the back frame
    parts = _legs(w / 2 - 0.06, d / 2 - 0.06, zf, 0.025, DARK_WOOD, round_=True)
    parts += [_slab(-w / 2, w / 2, -d / 2, d / 2, zf, zc, FABRIC), _slab(-w / 2, w / 2, ybk, d / 2, zc, h, FABRIC),
              _slab(-w / 2, -xa, -d / 2, ybk, zc, za, FABRIC), _slab(xa, w / 2, -d / 2, ybk, zc, za, FABRIC),
              _slab(-xa, xa, -d / 2 + 0.01, yb, zc, zs, CUSHION, visual=False),
              _slab(-xa, xa, yb, ybk, zs, h - 0.06, CUSHION, visual=False)]
    n = max(1, round(2 * xa / 0.6))
    cw = 2 * xa / n
    for a in (-xa + i * cw for i in range(n)):
        parts += [_slab(a + 0.004, a + cw - 0.004, -d / 2 + 0.01, yb, zc, zs, CUSHION, collide=False),
                  _slab(a + 0.004, a + cw - 0.004, yb, ybk, zs, h - 0.06, CUSHION, collide=False)]
    y_end = yb
    if n >= 2:  # two throw pillows leaning on the back cushions by the arms; keep objects off them
        y_end, ph = yb - 0.08, min(0.18, 0.45 * (h - zs))
        for s in (-1, 1):
            parts.append(box((s * (xa - 0.24), yb - 0.05, zs + ph + 0.01), (0.19, 0.05, ph), ACCENT,
                             collide=False, euler_deg=(-12, 0, 0)))
    return _one("Sofa", size, parts, [_surf("seat", "on", -xa, xa, -d / 2 + 0.01, y_end, zs)])


@builder("Ottoman")
def ottoman(size):
    w, d, h = size
    parts = _legs(w / 2 - 0.05, d / 2 - 0.05, 0.05, 0.02, DARK_WOOD, round_=True)
    top, surf = _top(size, CUSHION, 0.07)
    parts += [_slab(-w / 2, w / 2, -d / 2, d / 2, 0.05, h - 0.07, FABRIC), top]
    return _one("Ottoman", size, parts, [surf])


@builder("Chair")
def chair(size):
    """A wooden dining chair with a padded seat; the rear legs carry on up as the back posts."""
    w, d, h = size
    zs, leg = round(0.5 * h, 3), 0.02  # seat top, leg half-thickness
    yp = d / 2 - 2 * leg  # front of the back posts
    parts = _legs(w / 2 - leg, d / 2 - leg, zs - 0.04, leg, WOOD)
    parts += [_slab(-w / 2, w / 2, -d / 2, d / 2, zs - 0.04, zs - 0.02, WOOD),
              _slab(-w / 2 + 0.01, w / 2 - 0.01, -d / 2 + 0.01, yp, zs - 0.02, zs, FABRIC)]
    parts += [_slab(x0, x0 + 2 * leg, yp, d / 2, zs - 0.04, h, WOOD) for x0 in (-w / 2, w / 2 - 2 * leg)]
    parts += [_slab(-w / 2 + 2 * leg, w / 2 - 2 * leg, d / 2 - 0.03, d / 2 - 0.01, z0, z1, WOOD)
              for z0, z1 in ((h - 0.14, h - 0.02), (zs + 0.15, zs + 0.21))]  # top rail, middle slat
    return _one("Chair", size, parts, [_surf("seat", "on", -w / 2 + 0.01, w / 2 - 0.01, -d / 2 + 0.01, yp, zs)])


@builder("Bed")
def bed(size):
    """Foot end at -y, headboard against the wall at +y; objects rest on the blanket, not on the pillows."""
    w, d, h = size
    mt = round(0.8 * h, 3)  # mattress (blanket) top
    yh = d / 2 - 0.06  # headboard front
    yp = yh - 0.55  # where the pillows begin; a turned-down sheet lies just before them
    xm, xb = w / 2 - 0.04, w / 2 - 0.03  # mattress and blanket half widths
    parts = _legs(w / 2 - 0.06, d / 2 - 0.12, 0.08, 0.03, WOOD, round_=True)
    parts += [_slab(-w / 2 + 0.02, w / 2 - 0.02, -d / 2, yh, 0.08, 0.26, WOOD),
              _slab(-w / 2, w / 2, yh, d / 2, 0, h, WOOD),
              _slab(-xm, xm, -d / 2 + 0.02, yh - 0.01, 0.26, mt - 0.02, LINEN, collide=False),
              _slab(-xm, xm, -d / 2 + 0.02, yh - 0.01, 0.26, mt, LINEN, visual=False),
              _slab(-xb, xb, -d / 2 + 0.01, yp - 0.12, mt - 0.14, mt, BLANKET, collide=False),
              _slab(-xb, xb, yp - 0.12, yp, mt - 0.14, mt + 0.01, LINEN, collide=False)]
    n = 2 if w >= 1.2 else 1
    rx, rz = min(0.32, (w - 0.1) / (2 * n) - 0.02), min(0.07, (h - mt + 0.02) / 2 - 0.003)
    for i in range(n):
        centre = (-w / 2 + (i + 0.5) * w / n, yh - 0.25, mt - 0.02 + rz)
        parts.append(Part("ellipsoid", (rx, 0.2, rz), centre, rgba=LINEN, collide=False))
    return _one("Bed", size, parts, [_surf("mattress", "on", -xm, xm, -d / 2 + 0.02, yp - 0.12, mt)])


# ---- bathroom -----------------------------------------------------------------------------------------------


@builder("Toilet")
def toilet(size):
    """Bowl in front (smooth shell, lid closed), cistern at the back; things go on the lid and the cistern."""
    w, d, h = size
    zr, td = 0.52 * h, min(0.2, 0.3 * d)  # bowl rim, tank depth
    zl, yt = zr + 0.04, d / 2 - td  # closed lid top, tank front
    ax, ay = w / 2 - 0.02, (d - td + 0.08) / 2  # the bowl reaches under the tank
    yb = -d / 2 + ay
    c = min(ax, ay)
    bowl = [(c, 0), (0.09, 0), (0.1, 0.12), (0.06, 0.22), (0.01, zr - 0.06), (0, zr - 0.01), (0.005, zr),
            (0.045, zr), (0.07, zr - 0.06), (0.12, zr - 0.22), (c, zr - 0.24)]
    parts = [_shell(bowl, ax, ay, CERAMIC, center=(0, yb)),
             _shell([(c, zr), (0.005, zr), (0.0, zr + 0.02), (0.01, zl), (c, zl)], ax, ay, OFF_WHITE,
                    center=(0, yb)),  # seat and lid
             _slab(-ax + 0.03, ax - 0.03, yb - ay + 0.04, yt, 0, zl, CERAMIC, visual=False),
             _slab(-w / 2 + 0.01, w / 2 - 0.01, yt, d / 2 - 0.01, zr - 0.05, h - 0.025, CERAMIC),
             _slab(-w / 2, w / 2, yt - 0.01, d / 2, h - 0.025, h, CERAMIC),
             box((-w / 2 + 0.07, yt - 0.02, h - 0.07), (0.025, 0.01, 0.008), STEEL, collide=False)]  # flush
    surfs = [_surf("lid", "on", -0.7 * ax, 0.7 * ax, yb - 0.7 * ay, yt - 0.02, zl),
             _surf("tank", "on", -w / 2, w / 2, yt - 0.01, d / 2, h)]
    return _one("Toilet", size, parts, surfs)


@builder("Bathtub")
def bathtub(size):
    """A freestanding rounded tub with a spout and taps at the -x end; objects go on its floor."""
    w, d, h = size
    ax, ay, tb, wt = w / 2, d / 2, 0.06, 0.08  # floor top, rim width
    c = min(ax, ay)
    shell = [(c, 0), (0.04, 0), (0, 0.1), (0, h - 0.015), (0.015, h), (wt - 0.01, h), (wt, h - 0.02),
             (wt + 0.03, tb + 0.06), (wt + 0.06, tb), (c, tb)]
    parts = [_shell(shell, ax, ay, CERAMIC, p=6),
             _slab(-ax + wt, ax - wt, -ay + wt, ay - wt, 0, tb, CERAMIC, visual=False),
             _slab(-ax, -ax + wt, -ay, ay, 0, h, CERAMIC, visual=False),
             _slab(ax - wt, ax, -ay, ay, 0, h, CERAMIC, visual=False),
             _slab(-ax + wt, ax - wt, -ay, -ay + wt, 0, h, CERAMIC, visual=False),
             _slab(-ax + wt, ax - wt, ay - wt, ay, 0, h, CERAMIC, visual=False),
             cyl((-ax + wt + 0.05, 0, h - 0.07), 0.015, 0.06, STEEL, collide=False, euler_deg=(0, 90, 0)),
             cyl((-ax + wt + 0.2, 0, tb + 0.001), 0.03, 0.001, STEEL, collide=False)]  # drain
    parts += [cyl((-ax + wt + 0.015, s * 0.09, h - 0.07), 0.022, 0.015, STEEL, collide=False,
                  euler_deg=(0, 90, 0)) for s in (-1, 1)]
    m = wt + 0.06  # the inner wall slopes in to here at the floor
    return _one("Bathtub", size, parts, [_surf("basin", "basin", -ax + m, ax - m, -ay + m, ay - m, tb,
                                               clearance=h - tb)])


@builder("TowelHolder")
def towel_holder(size):
    """A free-standing towel rail: base plate, two posts and a top bar (flat-topped in collision)."""
    w, d, h = size
    xp, r, hy = w / 2 - 0.03, 0.015, min(0.015, d / 2)  # collision bar as wide as the drawn one
    parts = [_slab(-w / 2, w / 2, -d / 2, d / 2, 0, 0.02, DARK)]
    parts += [cyl((s * xp, 0, h / 2), 0.015, h / 2, STEEL) for s in (-1, 1)]
    parts += [cyl((0, 0, h - r), r, xp, STEEL, collide=False, euler_deg=(0, 90, 0)),
              cyl((0, 0, 0.55 * h), 0.01, xp, STEEL, collide=False, euler_deg=(0, 90, 0)),
              _slab(-xp, xp, -hy, hy, h - 2 * r, h, STEEL, visual=False)]
    return _one("TowelHolder", size, parts, [_surf("bar", "on", -xp, xp, -0.02, 0.02, h)])


@builder("GarbageCan")
def garbage_can(size):
    """An open steel pedal bin with a dark rim; things drop to its floor."""
    w, d, h = size
    ax, ay = w / 2, d / 2
    r, tb, wt = min(ax, ay), 0.015, 0.006
    body = [(r, 0), (0.015, 0), (0.002, h - 0.03), (wt + 0.002, h - 0.03), (wt + 0.013, tb), (r, tb)]
    parts = [_shell(body, ax, ay, STEEL),
             _shell([(0.0, h - 0.03), (0, h), (wt, h), (wt + 0.002, h - 0.03)], ax, ay, DARK),  # rim band
             _slab(-0.04, 0.04, -ay - 0.025, -ay + 0.03, 0.008, 0.025, DARK, collide=False)]  # pedal
    parts += hollow_cylinder(r - 0.008, h, 0.012, tb, STEEL)
    s = (r - 0.025) / np.sqrt(2)  # square inside the inner wall
    return _one("GarbageCan", size, parts, [_surf("basin", "basin", -s, s, -s, s, tb, clearance=h - tb,
                                                  margin=0.03)])


@builder("LaundryHamper")
def laundry_hamper(size):
    """A rounded wicker basket with a lid hinged along its back top edge (axis x, lifts up and back)."""
    w, d, h = size
    ax, ay, tb, wt, lt = w / 2, d / 2, 0.03, 0.015, 0.03  # floor top, wall, lid thickness
    zl, c = h - lt, min(w, d) / 2
    parts = [_shell([(c, 0), (0.01, 0), (0, 0.03), (0, zl), (wt, zl), (wt, tb), (c, tb)], ax, ay, WICKER, p=4),
             _slab(-ax + wt, ax - wt, -ay + wt, ay - wt, 0, tb, WICKER, visual=False),
             _slab(-ax, -ax + wt, -ay, ay, 0, zl, WICKER, visual=False),
             _slab(ax - wt, ax, -ay, ay, 0, zl, WICKER, visual=False),
             _slab(-ax + wt, ax - wt, -ay, -ay + wt, 0, zl, WICKER, visual=False),
             _slab(-ax + wt, ax - wt, ay - wt, ay, 0, zl, WICKER, visual=False)]
    # the lid's frame is on the hinge line (the back edge of the lid's top face), so the lid extends towards -y and
    # down; it opens to just short of upright, so nothing of it swings behind the hamper's back (a hamper stands
    # against a wall)
    lid = [_shell([(c, -lt), (0, -lt), (0, -0.01), (0.02, 0), (c, 0)], ax, ay, WICKER_DARK, p=4,
                  center=(0, -ay)),
           _slab(-ax + 0.01, ax - 0.01, -2 * ay + 0.01, -0.01, -lt, 0, WICKER_DARK, visual=False),
           box((0, -2 * ay - 0.008, -lt), (0.03, 0.008, 0.012), WICKER_DARK, collide=False)]  # front tab
    surf = _surf("inside", "in", -ax + wt, ax - wt, -ay + wt, ay - wt, tb, clearance=zl - tb, margin=0.05)
    lid_link = Link("lid", lid, pos=(0, ay, h), joint=Joint("hinge", (1, 0, 0), open=-1.55))
    return AssetModel("LaundryHamper", size, [Link("base", parts, surfaces=[surf]), lid_link])


# ---- decoration (no receptacles) ----------------------------------------------------------------------------


@builder("Television")
def television(size):
    """A thin black screen on a small foot."""
    w, d, h = size
    zb, fx, ty = min(0.08, 0.15 * h), min(0.2, 0.2 * w), min(0.012, d / 4)  # screen bottom, foot, panel
    parts = [_slab(-fx, fx, -d / 2, d / 2, 0, 0.012, BLACK),
             _slab(-0.03, 0.03, -ty, d / 2 - 0.01, 0.012, zb + 0.05, BLACK),  # neck
             _slab(-w / 2, w / 2, -ty, ty, zb, h, BLACK),
             _slab(-0.35 * w, 0.35 * w, ty, min(0.035, d / 2), zb + 0.05, h - 0.1, BLACK),  # back bulge
             _slab(-w / 2 + 0.012, w / 2 - 0.012, -ty - 0.0005, -ty, zb + 0.012, h - 0.012, SCREEN,
                   collide=False)]
    return _one("Television", size, parts)


@builder("FloorLamp")
def floor_lamp(size):
    w, d, h = size
    R, zs = min(w, d) / 2, h - 0.3  # shade bottom radius and height
    parts = [cyl((0, 0, 0.0125), min(0.14, 0.7 * R), 0.0125, DARK),
             cyl((0, 0, (zs + 0.16) / 2), 0.012, (zs + 0.16) / 2, DARK),
             _shell([(0, zs), (0.4 * R, h), (0.4 * R + 0.004, h), (0.004, zs), (0, zs)], R, R, LINEN),  # shade
             Part("sphere", (0.045,), (0, 0, zs + 0.12), rgba=WARM, collide=False)]
    return _one("FloorLamp", size, parts)


@builder("HousePlant")
def house_plant(size):
    """A terracotta pot with soil and a fan of long leaves (leaves are visual only)."""
    w, d, h = size
    R, hp = 0.36 * min(w, d), 0.3 * h  # pot radius, pot height
    pot = [(R, 0), (0.035, 0), (0.008, hp - 0.035), (0, hp - 0.035), (0, hp), (0.012, hp), (0.015, hp - 0.03),
           (R, hp - 0.03)]
    parts = [_shell(pot, R, R, TERRACOTTA), cyl((0, 0, hp - 0.035), R - 0.014, 0.006, SOIL, collide=False),
             cyl((0, 0, hp / 2), R - 0.01, hp / 2, TERRACOTTA, visual=False)]
    z0, room = hp - 0.03, min(w, d) / 2 - 0.05
    for i in range(9):
        tilt, yaw = np.radians((12, 26, 40)[i % 3]), np.radians(i * 137.5)  # golden angle: even spread
        length = 0.95 * min((h - z0) / np.cos(tilt), room / np.sin(tilt))
        u = np.array([np.sin(yaw) * np.sin(tilt), -np.cos(yaw) * np.sin(tilt), np.cos(tilt)])
        centre = tuple(float(v) for v in np.array([0, 0, z0]) + u * length / 2)
        parts.append(Part("ellipsoid", (0.04, 0.01, length / 2), centre, (np.degrees(tilt), 0, np.degrees(yaw)),
                          LEAF if i % 2 else LEAF_DARK, collide=False))
    return _one("HousePlant", size, parts)


def _hung_panel(category, size, frame, face):
    """A framed flat panel hung on a wall (back at +y) at its WALL_HUNG centre height.

    Returns the parts and the face rectangle (x0, x1, z0, z1) and its front y, for artwork."""
    w, d, h = size
    zc = max(WALL_HUNG[category], h / 2)
    z0, z1, f = zc - h / 2, zc + h / 2, min(0.05, 0.08 * min(w, h))
    yf = -d / 2 + 0.008  # the face is recessed behind the frame
    parts = [_slab(-w / 2, w / 2, -d / 2, d / 2, z0, z1, frame, visual=False),
             _slab(-w / 2, w / 2, -d / 2, d / 2, z1 - f, z1, frame, collide=False),
             _slab(-w / 2, w / 2, -d / 2, d / 2, z0, z0 + f, frame, collide=False),
             _slab(-w / 2, -w / 2 + f, -d / 2, d / 2, z0 + f, z1 - f, frame, collide=False),
             _slab(w / 2 - f, w / 2, -d / 2, d / 2, z0 + f, z1 - f, frame, collide=False),
             _slab(-w / 2 + f, w / 2 - f, yf, d / 2, z0 + f, z1 - f, face, collide=False)]
    return parts, (-w / 2 + f, w / 2 - f, z0 + f, z1 - f), yf


@builder("Painting")
def painting(size):
    """A landscape: sky, a green field, a sun."""
    parts, (x0, x1, z0, z1), yf = _hung_panel("Painting", size, DARK_WOOD, SKY)
    iw, ih = x1 - x0, z1 - z0
    parts += [_slab(x0, x1, yf - 0.001, yf, z0, z0 + 0.38 * ih, LEAF, collide=False),
              cyl((x0 + 0.72 * iw, yf - 0.0005, z0 + 0.7 * ih), 0.13 * min(iw, ih), 0.0005, ACCENT, collide=False,
                  euler_deg=(90, 0, 0))]
    return _one("Painting", size, parts)


@builder("Mirror")
def mirror(size):
    return _one("Mirror", size, _hung_panel("Mirror", size, STEEL, MIRROR)[0])
