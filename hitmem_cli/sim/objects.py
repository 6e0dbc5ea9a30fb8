"""Builders for carried objects. See ``assets.py`` for frame conventions (origin at the bottom centre).

Every builder takes the outer extents (x, y, z) and keeps all parts inside x in [-x/2, x/2], y in [-y/2, y/2],
z in [0, z]; long objects lie along x and fronts face -y. Collision is a handful of primitives whose lowest point
is at z = 0 so an object dropped on a table rests flat; round or thin objects get a flat "keel" or a box instead
of a rolling cylinder. The look comes from visual-only parts and meshes (lathes, sweeps, rounded slabs), with one
to three colours per object because ``mjcf`` fuses visual parts of one colour into one render mesh. Small
receptacles (Bowl, Cup, Mug, Pot, Pan, Plate, Box) carry a Surface whose height is exactly the top of a collision
primitive, and hollow ones are hollow in collision too. The one deliberate overhang: Towel and HandTowel hang
with their fold's inner top at size z, so the cloth of the fold (``TOWEL_CLOTH_M``) rises above it. Builders are
deterministic: "random" lumps are fixed sines.

May import numpy and trimesh only (like ``assets.py``); knows nothing of MuJoCo.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import trimesh

from .assets import AssetModel, Joint, Link, Part, Surface, box, builder, cyl, hollow_cylinder, lathe, mesh_part

RED = (0.8, 0.1, 0.1, 1.0)
CERAMIC = (0.9, 0.88, 0.8, 1.0)
WHITE = (0.93, 0.93, 0.92, 1.0)
CREAM = (0.95, 0.92, 0.82, 1.0)
BLACK = (0.06, 0.06, 0.07, 1.0)
DARK = (0.18, 0.18, 0.2, 1.0)
STEEL = (0.72, 0.73, 0.76, 1.0)
WOOD = (0.62, 0.43, 0.24, 1.0)
LEAF = (0.25, 0.55, 0.18, 1.0)
CARDBOARD = (0.72, 0.55, 0.36, 1.0)
SCREEN = (0.08, 0.12, 0.2, 1.0)
GHOST = (0.5, 0.5, 0.5, 1.0)  # colour of collision-only parts (never drawn)

# Cloth thickness of Towel and HandTowel. The fold's inner top, which rests on a towel-holder bar, is at size z
# (scene.py hangs them at bar height minus size z), so the fold itself rises this much above the size box.
TOWEL_CLOTH_M = 0.003


# ---- shared helpers -------------------------------------------------------------------------------------------


def _model(name, size, parts, surfaces=(), links=()) -> AssetModel:
    return AssetModel(name, tuple(size), [Link("base", list(parts), surfaces=list(surfaces)), *links])


def _moved(parts, dx=0.0, dy=0.0, dz=0.0) -> list[Part]:
    return [replace(p, pos=(p.pos[0] + dx, p.pos[1] + dy, p.pos[2] + dz)) for p in parts]


def _hidden(shape, size, pos, euler_deg=(0.0, 0.0, 0.0)) -> Part:
    """A collision-only primitive."""
    return Part(shape, tuple(size), tuple(pos), tuple(euler_deg), GHOST, visual=False)


def _look(shape, size, pos, rgba, euler_deg=(0.0, 0.0, 0.0)) -> Part:
    """A visual-only primitive."""
    return Part(shape, tuple(size), tuple(pos), tuple(euler_deg), tuple(rgba), collide=False)


def _mesh(m: trimesh.Trimesh, rgba) -> Part:
    m.fix_normals()  # consistent outward winding, or MuJoCo lights the faces from inside
    return mesh_part(m, rgba)


def _axis_matrix(direction, spin_deg=0.0) -> np.ndarray:
    """Rotation taking +z to ``direction``, after spinning ``spin_deg`` about z (orients hexagons)."""
    d = np.asarray(direction, float)
    r = trimesh.geometry.align_vectors([0.0, 0.0, 1.0], d / np.linalg.norm(d))
    return r @ trimesh.transformations.rotation_matrix(np.radians(spin_deg), [0, 0, 1])


def _axis_euler(direction) -> tuple[float, float, float]:
    return tuple(np.degrees(trimesh.transformations.euler_from_matrix(_axis_matrix(direction), axes="sxyz")))


def _along(shape, p0, p1, radius, rgba=GHOST, *, visual=False, collide=True) -> Part:
    """A cylinder or capsule from p0 to p1 (collision-only unless told)."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    return Part(shape, (radius, np.linalg.norm(p1 - p0) / 2), tuple((p0 + p1) / 2), _axis_euler(p1 - p0),
                tuple(rgba), visual=visual, collide=collide)


def _lathe_along(profile, p0, direction, rgba, *, sections=24, spin_deg=0.0) -> Part:
    """A visual solid of revolution whose (radius, distance from p0) profile runs along ``direction``."""
    m = trimesh.creation.revolve(np.asarray(profile, float), sections=sections)
    t = _axis_matrix(direction, spin_deg)
    t[:3, 3] = p0
    m.apply_transform(t)
    return _mesh(m, rgba)


def _rod(p0, p1, r0, r1, rgba, sections=16) -> Part:
    """A visual tapered rod (a cone when r1 = 0) from p0 to p1."""
    length = float(np.linalg.norm(np.subtract(p1, p0)))
    return _lathe_along([(0, 0), (r0, 0), (r1, length), (0, length)], p0, np.subtract(p1, p0), rgba, sections=sections)


def _sweep(path, plane_normal, section, rgba) -> Part:
    """A visual tube: the 2-D ``section`` (offsets along the path's in-plane normal and along ``plane_normal``)
    swept along a planar polyline ``path`` and capped at both ends (mug handles, a towel's fold)."""
    path, sec, b = np.asarray(path, float), np.asarray(section, float), np.asarray(plane_normal, float)
    nrm = np.cross(b, np.gradient(path, axis=0))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    n, k = len(path), len(sec)
    verts = (path[:, None, :] + sec[None, :, :1] * nrm[:, None, :] + sec[None, :, 1:] * b).reshape(-1, 3)
    verts = np.vstack([verts, path[0], path[-1]])
    faces = []
    for i in range(n - 1):
        for j in range(k):
            a, c = i * k + j, i * k + (j + 1) % k
            faces += [(a, c, c + k), (a, c + k, a + k)]
    for j in range(k):
        faces += [(n * k, (j + 1) % k, j), (n * k + 1, (n - 1) * k + j, (n - 1) * k + (j + 1) % k)]
    return _mesh(trimesh.Trimesh(verts, faces, process=True), rgba)


def _smooth(points, iterations=3) -> np.ndarray:
    """Chaikin corner cutting of an open polyline (end points kept): smooth lathe profiles from a few points."""
    p = np.asarray(points, float)
    for _ in range(iterations):
        q = np.empty((2 * len(p) - 2, p.shape[1]))
        q[0::2] = 0.75 * p[:-1] + 0.25 * p[1:]
        q[1::2] = 0.25 * p[:-1] + 0.75 * p[1:]
        p = np.vstack([p[:1], q, p[-1:]])
    return p


def _circle(r, n=10):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.stack([r * np.cos(a), r * np.sin(a)], axis=1)


def _plate(poly_xy, z0, z1, rgba) -> Part:
    """A visual flat plate: a star-shaped polygon (x, y) extruded from z0 to z1 (blades, spatula heads)."""
    p = np.asarray(poly_xy, float)
    n = len(p)
    c = p.mean(axis=0)
    verts = np.vstack([np.c_[p, np.full(n, z0)], np.c_[p, np.full(n, z1)], [[*c, z0], [*c, z1]]])
    faces = []
    for i in range(n):
        j = (i + 1) % n
        faces += [(2 * n, j, i), (2 * n + 1, n + i, n + j), (i, j, n + j), (i, n + j, n + i)]
    return _mesh(trimesh.Trimesh(verts, faces, process=True), rgba)


def _blob(half, rgba, *, e_xy=0.3, e_z=(0.5, 0.5), pos=(0.0, 0.0, 0.0), subdiv=3, shape_z=None) -> Part:
    """A visual rounded slab (superellipsoid) with half extents ``half`` standing on pos. Exponents below 1 make
    it boxier (soap, pillow); e_xy may be (x, y), and e_z = (bottom, top) gives a loaf a flat base and a domed
    top. ``shape_z(u)`` may reshape the unit heights u[:, 2] in [-1, 1] (a pillow's puff, a cloth's folds)."""
    s = trimesh.creation.icosphere(subdivisions=subdiv)
    v = s.vertices
    ex, ey = np.broadcast_to(e_xy, 2)
    u = np.sign(v) * np.abs(v) ** np.c_[np.full(len(v), ex), np.full(len(v), ey), np.where(v[:, 2] < 0, *e_z)]
    if shape_z is not None:
        u[:, 2] = shape_z(u)
    s.vertices = u * np.asarray(half) + np.asarray(pos) + [0, 0, half[2]]
    return _mesh(s, rgba)


def _lumpy(radii, centre, rgba, *, amp=0.12, phase=0.0, subdiv=3) -> Part:
    """A visual bumpy ellipsoid (potato, lettuce leaves): fixed sines shrink it by up to ``amp``, never grow it,
    so it stays inside its radii."""
    s = trimesh.creation.icosphere(subdivisions=subdiv)
    v = s.vertices
    bumps = np.sin(5 * v[:, 0] + phase) * np.sin(4 * v[:, 1] + 2 * phase) * np.sin(6 * v[:, 2] + 1.3 + phase)
    s.vertices = v * (1 - amp * (0.5 + 0.5 * bumps))[:, None] * np.asarray(radii) + np.asarray(centre)
    return _mesh(s, rgba)


def _basin(r_bottom, r_top, height, wall, floor, *, at=(0.0, 0.0), rings=2) -> list[Part]:
    """Collision of an open round container whose outer radius flares from r_bottom to r_top: a floor disc
    (its top at ``floor`` is the basin surface) and stacked wall rings. Each ring uses the radius at its lower end,
    pulled in by wall/2 because hollow_cylinder's rotated wall boxes reach that far past the radius they get."""
    parts = [cyl((0, 0, floor / 2), r_bottom - wall / 2, floor / 2, GHOST, visual=False)]
    zs = np.linspace(0.0, height, rings + 1)
    for z0, z1 in zip(zs[:-1], zs[1:], strict=True):
        r = r_bottom + (r_top - r_bottom) * z0 / height
        parts += hollow_cylinder(r - wall / 2, z1 - z0, wall, 0.001, GHOST, segments=12, z0=z0)[1:]
    return _moved(parts, at[0], at[1])


def _vessel(r_bottom, r_top, height, wall, floor, rgba, *, at=(0.0, 0.0), surface=0.6, rings=2):
    """An open round container (bowl, cup, mug, pot, pan): its visual lathe, its hollow collision and the basin
    surface on its inner floor, ``surface`` x r_bottom square."""
    body = lathe([(0, 0), (r_bottom, 0), (r_top, height), (r_top - wall, height), (r_bottom - wall, floor),
                  (0, floor)], rgba, sections=32)
    parts = _moved([body], at[0], at[1]) + _basin(r_bottom, r_top, height, max(wall, 0.005), floor, at=at,
                                                   rings=1 if r_top == r_bottom else rings)
    half = surface * r_bottom
    return parts, Surface("basin", "basin", (at[0], at[1], floor), (half, half), height - floor)


# ---- food -----------------------------------------------------------------------------------------------------


@builder("Apple")
def apple(size):
    r, h = size[0] / 2, size[2] - 0.01  # the stem takes the top centimetre
    parts = [Part("ellipsoid", (r, size[1] / 2, h / 2), (0, 0, h / 2), rgba=RED),
             _rod((0, 0, h - 0.006), (0.002, 0, size[2]), 0.0025, 0.002, (0.35, 0.2, 0.1, 1)),
             _look("ellipsoid", (0.012, 0.005, 0.0015), (0.01, 0, h + 0.001), LEAF, (0, -20, 0))]
    return _model("Apple", size, parts)


@builder("Tomato")
def tomato(size):
    rx, ry, h = size[0] / 2, size[1] / 2, size[2] - 0.003
    parts = [Part("ellipsoid", (rx, ry, h / 2), (0, 0, h / 2), rgba=(0.9, 0.2, 0.08, 1))]
    for a in np.radians(np.arange(0, 360, 72)):  # the green calyx star on top
        parts.append(_look("box", (0.008, 0.0025, 0.001), (0.008 * np.cos(a), 0.008 * np.sin(a), h + 0.0005), LEAF,
                           (0, 12, np.degrees(a))))
    parts.append(_rod((0, 0, h - 0.004), (0, 0, size[2]), 0.002, 0.0015, LEAF))
    return _model("Tomato", size, parts)


@builder("Egg")
def egg(size):
    a, h = min(size[:2]) / 2, size[2]
    t = np.linspace(0, np.pi, 25)
    r = np.sin(t) * (1 - 0.14 * np.cos(t))  # broad end down, narrow end up
    profile = np.c_[a * r / r.max(), h / 2 * (1 - np.cos(t))]
    profile[[0, -1], 0] = 0
    parts = [lathe(profile, (0.93, 0.85, 0.72, 1)), _hidden("ellipsoid", (a * 0.95, a * 0.95, h / 2), (0, 0, h / 2)),
             _hidden("cylinder", (0.35 * a, 0.0015), (0, 0, 0.0015))]  # a flat base so the egg stands
    return _model("Egg", size, parts)


@builder("Potato")
def potato(size):
    half = np.asarray(size) / 2
    parts = [_lumpy(half, (0, 0, half[2]), (0.62, 0.45, 0.26, 1), amp=0.1, phase=0.7),
             _hidden("ellipsoid", half * [0.92, 0.92, 0.95], (0, 0, half[2] * 0.95)),
             _hidden("box", half * [0.6, 0.5, 0.1], (0, 0, half[2] * 0.1))]
    return _model("Potato", size, parts)


@builder("Lettuce")
def lettuce(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    greens = ((0.35, 0.65, 0.2, 1), (0.55, 0.8, 0.35, 1))
    parts = [_lumpy((hx * 0.62, hy * 0.62, h * 0.38), (0, 0, h * 0.6), greens[1], amp=0.1)]
    for k in range(7):  # overlapping outer leaves around a paler heart
        a = 2 * np.pi * k / 7
        parts.append(_lumpy((hx * 0.55, hy * 0.5, h * 0.42), (hx * 0.4 * np.cos(a), hy * 0.4 * np.sin(a), h * 0.42),
                            greens[k % 2], amp=0.15, phase=k))
    parts += [_hidden("ellipsoid", (hx * 0.9, hy * 0.9, h / 2), (0, 0, h / 2)),
              _hidden("cylinder", (hx * 0.4, 0.004), (0, 0, 0.004))]
    return _model("Lettuce", size, parts)


@builder("Bread")
def bread(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    crust = (0.72, 0.48, 0.22, 1)
    # low exponent along x: square-ended loaf; the top is domed across y
    parts = [_blob((hx, hy, h / 2), crust, e_xy=(0.25, 0.6), e_z=(0.2, 0.85)),
             _hidden("box", (hx * 0.92, hy * 0.88, h * 0.3), (0, 0, h * 0.3)),
             _hidden("ellipsoid", (hx * 0.95, hy * 0.92, h * 0.5), (0, 0, h * 0.5))]
    return _model("Bread", size, parts)


# ---- kitchen receptacles --------------------------------------------------------------------------------------


@builder("Bowl")
def bowl(size):
    r = min(size[:2]) / 2
    parts, basin = _vessel(r * 0.55, r, size[2], 0.006, 0.008, CERAMIC)
    return _model("Bowl", size, parts, [basin])


@builder("Cup")
def cup(size):
    r = min(size[:2]) / 2  # a tumbler: tapered, thin-walled
    parts, basin = _vessel(r * 0.72, r, size[2], 0.003, 0.006, (0.75, 0.85, 0.92, 1))
    return _model("Cup", size, parts, [basin])


@builder("Mug")
def mug(size):
    r, h = size[1] / 2, size[2]
    cx = -size[0] / 2 + r  # the body sits at -x, the handle reaches +x
    grip, glaze = 0.006, (0.2, 0.35, 0.65, 1)
    parts, basin = _vessel(r, r, h, 0.004, 0.008, glaze, at=(cx, 0), surface=0.5)
    reach = size[0] / 2 - grip - (cx + r)  # how far the handle's tube centre bulges out of the wall
    a = np.linspace(np.pi / 2, -np.pi / 2, 17)
    zc, hz = h * 0.52, h * 0.3
    path = np.c_[cx + r - 0.003 + (reach + 0.003) * np.cos(a), np.zeros_like(a), zc + hz * np.sin(a)]
    parts += [_sweep(path, (0, 1, 0), _circle(grip), glaze),
              _hidden("box", (grip, grip, hz), (size[0] / 2 - grip, 0, zc)),
              _hidden("box", (reach / 2, grip * 0.8, grip * 0.8), (cx + r + reach / 2, 0, zc + hz)),
              _hidden("box", (reach / 2, grip * 0.8, grip * 0.8), (cx + r + reach / 2, 0, zc - hz))]
    return _model("Mug", size, parts, [basin])


@builder("Plate")
def plate(size):
    r, h = min(size[:2]) / 2, size[2]
    top, flat = 0.4 * h, 0.68 * r  # the food-bearing face and its radius; the rim rises outside it
    vis = lathe([(0, 0), (flat * 0.85, 0), (flat * 0.9, top * 0.6), (r, h * 0.92), (r, h), (r - 0.004, h),
                 (flat, top), (0, top)], WHITE, sections=32)
    # a coloured band on the rim, so the plate reads as one from above
    band = trimesh.creation.torus(0.88 * r, 0.0015, major_sections=48, minor_sections=6)
    band.apply_translation([0, 0, top + (h - top) * (0.88 * r - flat) / (r - 0.004 - flat) + 0.0004])
    rim = hollow_cylinder(r - 0.006, h - top * 0.6, 0.008, 0.001, GHOST, segments=16, z0=top * 0.6)[1:]
    parts = [vis, _mesh(band, (0.2, 0.35, 0.6, 1)), cyl((0, 0, top / 2), flat, top / 2, GHOST, visual=False), *rim]
    return _model("Plate", size, parts, [Surface("top", "on", (0, 0, top), (flat * 0.7, flat * 0.7))])


def _loop_handle(x_root, x_tip, width, z, grip, rgba) -> Part:
    """A visual D-shaped horizontal loop handle from a pot's wall at x_root out to x_tip."""
    a = np.linspace(-np.pi / 2, np.pi / 2, 13)
    path = np.c_[x_root + (x_tip - x_root) * np.clip(np.cos(a), 0, 1) ** 0.6, width * np.sin(a), np.full_like(a, z)]
    return _sweep(path, (0, 0, 1), _circle(grip), rgba)


@builder("Pot")
def pot(size):
    r, h, grip = size[1] / 2, size[2], 0.006
    parts, basin = _vessel(r, r, h, 0.004, 0.006, STEEL)
    x_tip = size[0] / 2 - grip
    for s in (-1, 1):  # two loop handles
        parts.append(_loop_handle(s * (r - 0.002), s * x_tip, 0.035, h * 0.82, grip, BLACK))
        parts.append(_hidden("box", ((x_tip - r) / 2 + grip, 0.035, grip), (s * (r + x_tip) / 2, 0, h * 0.82)))
    return _model("Pot", size, parts, [basin])


@builder("Pan")
def pan(size):
    r_top, h = size[1] / 2, size[2] * 0.8
    cx = -size[0] / 2 + r_top  # the pan sits at -x, its long handle reaches +x
    parts, basin = _vessel(r_top * 0.82, r_top, h, 0.004, 0.005, DARK, at=(cx, 0))
    # the handle rises from the rim to the top of the size box
    x0, x1 = cx + r_top - 0.01, size[0] / 2 - 0.01
    z0, z1 = h * 0.7, size[2] - 0.008
    pitch = -np.degrees(np.arctan2(z1 - z0, x1 - x0))
    half = (np.hypot(x1 - x0, z1 - z0) / 2, 0.013, 0.006)
    handle = _blob(np.array(half) * 0.999, WOOD, e_xy=0.35, e_z=(0.6, 0.6))
    parts += [replace(handle, mesh=handle.mesh.apply_translation([0, 0, -half[2]]),
                      pos=((x0 + x1) / 2, 0, (z0 + z1) / 2), euler_deg=(0, pitch, 0)),
              _hidden("box", half, ((x0 + x1) / 2, 0, (z0 + z1) / 2), (0, pitch, 0))]
    return _model("Pan", size, parts, [basin])


@builder("Kettle")
def kettle(size):
    r, h = size[1] / 2, size[2]
    cx = size[0] / 2 - r  # the body sits at +x so the spout has room at -x
    enamel = (0.75, 0.15, 0.12, 1)
    top = h * 0.66
    body = lathe(_smooth([(0, 0), (r * 0.9, 0), (r, h * 0.06), (r, h * 0.25), (r * 0.85, h * 0.48),
                          (r * 0.5, top - 0.004), (r * 0.45, top), (0, top)]), enamel, sections=32)
    spout0 = np.array([cx - r * 0.7, 0, h * 0.15])
    spout1 = np.array([-size[0] / 2 + 0.008, 0, h * 0.55])
    a = np.linspace(np.pi, 0, 17)
    hx, hz = r * 0.6, h - top - 0.01
    path = np.c_[cx + hx * np.cos(a), np.zeros_like(a), top - 0.02 + (hz + 0.012) * np.sin(a)]
    parts = [_moved([body], cx)[0], _rod(spout0, spout1, 0.017, 0.007, enamel),
             _sweep(path, (0, 1, 0), _circle(0.008), BLACK),
             _look("cylinder", (r * 0.42, 0.003), (cx, 0, top + 0.002), BLACK),  # lid
             _look("sphere", (0.01,), (cx, 0, top + 0.01), BLACK),  # lid knob
             _hidden("cylinder", (r * 0.98, h * 0.2), (cx, 0, h * 0.2)),
             _hidden("cylinder", (r * 0.7, (top - h * 0.4) / 2), (cx, 0, (top + h * 0.4) / 2)),
             _along("capsule", spout0, spout1 + [0.004, 0, -0.004], 0.01),
             _hidden("box", (hx * 0.7, 0.008, 0.008), (cx, 0, h - 0.01))]
    return _model("Kettle", size, parts)


# ---- cutlery --------------------------------------------------------------------------------------------------


def _handle(x0, x1, width, height, rgba) -> list[Part]:
    """A rounded handle lying along x from x0 to x1 on the floor, and its collision box."""
    half = ((x1 - x0) / 2, width / 2, height / 2)
    mid = ((x0 + x1) / 2, 0, 0)
    return [_blob(half, rgba, e_xy=0.4, e_z=(0.6, 0.6), pos=mid), _hidden("box", half, (mid[0], 0, half[2]))]


def _flat(x0, x1, width, thick=0.003) -> Part:
    """The collision box of a flat head (blade, tines) lying on the floor, at least 3 mm thick."""
    return _hidden("box", ((x1 - x0) / 2, width / 2, thick / 2), ((x0 + x1) / 2, 0, thick / 2))


@builder("Knife")
def knife(size):
    L, w, h = size
    xh = L / 2 - 0.38 * L  # blade | handle boundary
    blade = [(xh, -w * 0.45), (xh, w * 0.42), (-L / 2, w * 0.38), (-L / 2 + 0.03, w * 0.05),
             (-L / 2 + 0.09, -w * 0.3), (xh - 0.04, -w * 0.45)]
    parts = [_plate(blade, 0.0005, 0.0025, STEEL), _flat(-L / 2, xh + 0.005, w * 0.9),
             *_handle(xh, L / 2, w * 0.75, h, BLACK)]
    for x in (xh + 0.025, L / 2 - 0.03):  # rivets
        parts.append(_look("cylinder", (0.0025, 0.0008), (x, 0, h - 0.0018), STEEL))
    return _model("Knife", size, parts)


@builder("ButterKnife")
def butter_knife(size):
    L, w, h = size
    xh = L / 2 - 0.45 * L
    a = np.linspace(np.pi / 2, 3 * np.pi / 2, 9)
    tip = np.c_[-L / 2 + w * 0.42 + w * 0.42 * np.cos(a), w * 0.42 * np.sin(a)]  # rounded, blunt end
    blade = [(xh, w * 0.3), *[tuple(p) for p in tip], (xh, -w * 0.3)]
    parts = [_plate(blade, 0.0005, 0.0022, STEEL), _flat(-L / 2, xh, w * 0.8),
             *_handle(xh - 0.005, L / 2, w * 0.7, h * 0.75, STEEL)]
    return _model("ButterKnife", size, parts)


@builder("Fork")
def fork(size):
    L, w, h = size
    x_neck, x_tines = -L / 2 + 0.075, -L / 2 + 0.035
    head = [(x_neck + 0.01, -0.003), (x_neck + 0.01, 0.003), (x_neck - 0.01, w * 0.42), (x_tines, w * 0.48),
            (x_tines, -w * 0.48), (x_neck - 0.01, -w * 0.42)]
    parts = [_plate(head, 0.0005, 0.0022, STEEL),
             _plate([(x_neck, -0.003), (L / 2 - 0.025, -w * 0.36), (L / 2, -w * 0.25), (L / 2, w * 0.25),
                     (L / 2 - 0.025, w * 0.36), (x_neck, 0.003)], 0.0005, 0.0027, STEEL),
             _flat(-L / 2, x_neck, w), _flat(x_neck, L / 2, w * 0.7)]
    tine_w = w * 0.96 / 7  # four tines, three gaps
    for k in range(4):
        y = -w * 0.48 + tine_w * (2 * k + 0.5)
        parts.append(_look("box", ((x_tines + L / 2) / 2 + 0.001, tine_w / 2, 0.0008),
                           ((x_tines - L / 2) / 2, y, 0.0013), STEEL))
    return _model("Fork", size, parts)


@builder("Spoon")
def spoon(size):
    L, w, h = size
    rx, ry = 0.155 * L, w / 2
    cx = -L / 2 + rx
    dish = trimesh.creation.revolve([(0, 0), (0.6, 0.12), (1, 0.55), (0.93, 0.55), (0.55, 0.2), (0, 0.1)], sections=24)
    dish.apply_scale([rx, ry, 0.012 / 0.55])
    x_end = cx + rx - 0.003
    parts = [_mesh(dish.apply_translation([cx, 0, 0]), STEEL),
             # the neck climbs from the handle on the floor to the bowl's rim
             _look("box", (0.016, 0.0035, 0.0012), (x_end + 0.014, 0, 0.0065), STEEL, (0, 22, 0)),
             _plate([(x_end + 0.025, -0.003), (L / 2 - 0.02, -w * 0.3), (L / 2, -w * 0.2), (L / 2, w * 0.2),
                     (L / 2 - 0.02, w * 0.3), (x_end + 0.025, 0.003)], 0.0005, 0.0027, STEEL),
             _hidden("box", (rx * 0.8, ry * 0.7, 0.003), (cx, 0, 0.003)), _flat(x_end + 0.025, L / 2, w * 0.5)]
    return _model("Spoon", size, parts)


@builder("Spatula")
def spatula(size):
    L, w, h = size
    x_head = -L / 2 + 0.11
    parts = [_flat(-L / 2, x_head, w * 0.95)]
    n_strips = 5  # slotted turner: strips with gaps
    strip = w * 0.9 / (2 * n_strips - 1)
    for k in range(n_strips):
        y = -w * 0.45 + strip * (2 * k + 0.5)
        parts.append(_look("box", (0.045, strip / 2, 0.001), (x_head - 0.06, y, 0.0015), BLACK))
    parts += [_look("box", (0.007, w * 0.47, 0.0012), (x_head - 0.01, 0, 0.0017), BLACK),
              _plate([(x_head - 0.005, -w * 0.3), (x_head - 0.005, w * 0.3), (x_head + 0.04, 0.008),
                      (x_head + 0.04, -0.008)], 0.0005, 0.003, BLACK),
              *_handle(x_head + 0.035, L / 2, 0.024, h, WOOD)]
    return _model("Spatula", size, parts)


# ---- small kitchen things -------------------------------------------------------------------------------------


def _shaker(size, cap_rgba):
    """Salt and pepper shakers are the same glass body; only the cap colour tells them apart."""
    r, h = min(size[:2]) / 2, size[2]
    hb = h * 0.72
    glass = (0.85, 0.88, 0.9, 1)
    cap = lathe([(0, hb - 0.004), (r * 0.9, hb - 0.004), (r * 0.9, h - 0.008), (r * 0.6, h), (0, h)], cap_rgba)
    return [lathe([(0, 0), (r, 0), (r, hb * 0.15), (r * 0.85, hb * 0.6), (r * 0.92, hb), (0, hb)], glass),
            cap, _hidden("cylinder", (r * 0.95, h / 2), (0, 0, h / 2))]


@builder("SaltShaker")
def salt_shaker(size):
    return _model("SaltShaker", size, _shaker(size, STEEL))


@builder("PepperShaker")
def pepper_shaker(size):
    return _model("PepperShaker", size, _shaker(size, BLACK))


@builder("DishSponge")
def dish_sponge(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    foam = h * 0.72
    parts = [_blob((hx, hy, foam / 2), (0.95, 0.82, 0.2, 1), e_xy=0.15, e_z=(0.25, 0.25)),
             box((0, 0, (foam + h) / 2), (hx * 0.99, hy * 0.99, (h - foam) / 2), (0.15, 0.5, 0.25, 1), collide=False),
             _hidden("box", (hx, hy, h / 2), (0, 0, h / 2))]
    return _model("DishSponge", size, parts)


# ---- living room and desk -------------------------------------------------------------------------------------


@builder("Box")
def cardboard_box(size):
    w, d, h = size
    t, lid_t = 0.005, 0.004
    wall_h = h - lid_t
    parts = [box((0, 0, t / 2), (w / 2, d / 2, t / 2), CARDBOARD),
             box((-w / 2 + t / 2, 0, wall_h / 2), (t / 2, d / 2, wall_h / 2), CARDBOARD),
             box((w / 2 - t / 2, 0, wall_h / 2), (t / 2, d / 2, wall_h / 2), CARDBOARD),
             box((0, -d / 2 + t / 2, wall_h / 2), (w / 2 - t, t / 2, wall_h / 2), CARDBOARD),
             box((0, d / 2 - t / 2, wall_h / 2), (w / 2 - t, t / 2, wall_h / 2), CARDBOARD)]
    # the lid's frame is its hinge on the back top edge; opening by -1.9 rad swings its front edge up and back
    tape = (0.85, 0.78, 0.6, 1)
    lid = Link("lid", [box((0, -d / 2, 0), (w / 2, d / 2, lid_t / 2), CARDBOARD),
                       box((0, -d / 2, 0.0004), (0.03, d / 2, lid_t / 2), tape, collide=False),
                       box((0, -d + 0.02, -0.02), (0.03, 0.0004, 0.02), tape, collide=False)],
               pos=(0, d / 2, h - lid_t / 2), joint=Joint("hinge", (1, 0, 0), open=-1.9))
    inside = Surface("in", "in", (0, 0, t), (w / 2 - 3 * t, d / 2 - 3 * t), clearance_m=wall_h - t)
    return _model("Box", size, parts, [inside], [lid])


@builder("RemoteControl")
def remote_control(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    hb = h - 0.002  # buttons stand 2 mm proud
    parts = [_blob((hx, hy * 0.8, hb / 2), DARK, e_xy=0.3, e_z=(0.4, 0.4)),
             _hidden("box", (hx * 0.97, hy * 0.75, hb / 2), (0, 0, hb / 2)),
             _look("cylinder", (0.0045, 0.0014), (-hx * 0.78, 0, h - 0.0014), RED)]
    for i in range(4):
        for j in (-1, 0, 1):
            parts.append(_look("cylinder", (0.0035, 0.0013), (-hx * 0.45 + i * 0.022, j * hy * 0.42, h - 0.0013),
                               (0.6, 0.6, 0.62, 1)))
    return _model("RemoteControl", size, parts)


@builder("Laptop")
def laptop(size):
    w, d, h = size
    base_t, lid_t, tilt = 0.018, 0.006, np.radians(14)
    screen_h = (h - base_t) / np.cos(tilt) - lid_t  # the open screen leans back by ``tilt``
    y_hinge = d / 2 - screen_h * np.sin(tilt) - lid_t
    y_front = -d / 2
    parts = [box((0, (y_front + y_hinge) / 2, base_t / 2), (w / 2, (y_hinge - y_front) / 2, base_t / 2), STEEL),
             box((0, y_hinge - 0.075, base_t + 0.0002), (w / 2 - 0.02, 0.055, 0.0004), BLACK, collide=False),
             box((0, y_front + 0.035, base_t + 0.0002), (0.04, 0.025, 0.0003), SCREEN, collide=False)]
    up = np.array([0, np.sin(tilt), np.cos(tilt)])
    front = np.array([0, -np.cos(tilt), np.sin(tilt)])  # the screen's viewing side
    centre = np.array([0, y_hinge, base_t]) + up * screen_h / 2 + np.array([0, lid_t / 2 * np.cos(tilt), 0])
    euler = (-np.degrees(tilt), 0, 0)
    parts += [box(centre, (w / 2, lid_t / 2, screen_h / 2), STEEL, euler_deg=euler),
              box(centre + front * (lid_t / 2 + 0.0002), (w / 2 - 0.012, 0.0003, screen_h / 2 - 0.012),
                  SCREEN, collide=False, euler_deg=euler)]
    return _model("Laptop", size, parts)


@builder("Pillow")
def pillow(size):
    half = (size[0] / 2, size[1] / 2, size[2] / 2)
    # puffy in the middle, thin at the seams: thickness falls off towards the edges
    puff = lambda u: u[:, 2] * (0.35 + 0.65 * (1 - u[:, 0] ** 4) * (1 - u[:, 1] ** 4))  # noqa: E731
    body = _blob(half, (0.78, 0.82, 0.9, 1), e_xy=0.35, e_z=(0.8, 0.8), shape_z=puff, subdiv=4)
    parts = [body, _hidden("box", (half[0] * 0.8, half[1] * 0.8, half[2] * 0.75), (0, 0, half[2] * 0.75))]
    return _model("Pillow", size, parts)


@builder("KeyChain")
def key_chain(size):
    L, w, h = size
    r_ring = w / 2 - 0.0035
    cx = -L / 2 + r_ring + 0.0015
    ring = trimesh.creation.torus(r_ring, 0.0013, major_sections=24, minor_sections=8)
    parts = [_mesh(ring.apply_translation([cx, 0, 0.0013]), STEEL),
             _hidden("box", (L / 2, w / 2 * 0.8, 0.002), (0, 0, 0.002))]
    brass, k = (0.8, 0.65, 0.3, 1), L / 0.08  # k: lengths below are for an 8 cm chain
    for yaw, z, rgba in ((14, 0.0026, STEEL), (-14, 0.0052, brass)):
        a = np.radians(yaw)
        along = np.array([np.cos(a), np.sin(a)])
        head = np.array([cx + r_ring + 0.004 * k, 0]) + 0.004 * k * along
        tip = head + 0.034 * k * along
        parts += [_look("cylinder", (0.0075 * min(k, 1), 0.0011), (*head, z), rgba),
                  _look("box", (0.017 * k, 0.0028, 0.001), (*((head + tip) / 2), z), rgba, (0, 0, yaw))]
        for j in range(3):  # the cut teeth
            p = head + (0.018 + 0.007 * j) * k * along
            parts.append(_look("box", (0.002, 0.0015, 0.001), (p[0], p[1] - 0.003, z), rgba, (0, 0, yaw)))
    return _model("KeyChain", size, parts)


@builder("CreditCard")
def credit_card(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    parts = [box((0, 0, h / 2 - 0.0002), (hx, hy, h / 2 - 0.0002), (0.15, 0.3, 0.65, 1), collide=False),
             _look("box", (0.0065, 0.005, 0.0002), (-hx * 0.6, hy * 0.15, h - 0.0002), (0.85, 0.72, 0.35, 1)),
             _look("box", (hx * 0.75, 0.0015, 0.0002), (0, -hy * 0.45, h - 0.0002), (0.85, 0.72, 0.35, 1)),
             _hidden("box", (hx, hy, h / 2), (0, 0, h / 2))]
    return _model("CreditCard", size, parts)


@builder("Vase")
def vase(size):
    r, h = min(size[:2]) / 2, size[2]
    outside = _smooth([(r * 0.6, 0), (r * 0.95, h * 0.25), (r, h * 0.4), (r * 0.75, h * 0.62), (r * 0.36, h * 0.78),
                       (r * 0.32, h * 0.9), (r * 0.48, h)])
    profile = [(0, 0), *outside, (r * 0.4, h), (r * 0.24, h * 0.88), (0, h * 0.86)]
    parts = [lathe(profile, (0.2, 0.5, 0.55, 1), sections=32), _hidden("cylinder", (r * 0.9, h * 0.3), (0, 0, h * 0.3)),
             _hidden("cylinder", (r * 0.4, h * 0.2), (0, 0, h * 0.8))]
    return _model("Vase", size, parts)


@builder("Watch")
def watch(size):
    w, L, h = size
    rc = w / 2 - 0.003  # case radius; the crown sticks out past it
    band = (0.1, 0.08, 0.06, 1)
    parts = [box((0, 0, 0.0015), (w * 0.3, L / 2 - 0.008, 0.0015), band),
             box((0, L / 2 - 0.007, 0.002), (w * 0.33, 0.007, 0.002), STEEL),
             cyl((0, 0, h * 0.42), rc, h * 0.42, STEEL),
             _look("cylinder", (0.0016, 0.0015), (rc + 0.0015, 0, h * 0.5), STEEL, (0, 90, 0)),
             _look("cylinder", (rc - 0.002, 0.0008), (0, 0, h * 0.84), WHITE),
             _look("box", (0.0006, rc * 0.35, 0.0003), (0, rc * 0.3, h * 0.84 + 0.001), band),  # the hands
             _look("box", (rc * 0.5, 0.0005, 0.0003), (rc * 0.45, 0, h * 0.84 + 0.001), band)]
    return _model("Watch", size, parts)


@builder("Newspaper")
def newspaper(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    paper, ink = (0.9, 0.89, 0.84, 1), (0.45, 0.45, 0.47, 1)
    t = h * 0.85
    parts = [box((0.004, 0, t / 2), (hx - 0.004, hy, t / 2), paper),
             _look("cylinder", (t / 2, hy), (-hx + t / 2, 0, t / 2), paper, (90, 0, 0)),  # the rounded fold
             _look("box", (hx * 0.8, hy * 0.12, 0.0003), (0, hy * 0.75, t), ink)]  # headline
    for k in range(4):  # text columns
        parts.append(_look("box", (hx * 0.17, hy * 0.6, 0.0003), (-hx * 0.6 + k * hx * 0.4, -hy * 0.12, t), ink))
    return _model("Newspaper", size, parts)


@builder("Statue")
def statue(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    stone, plinth = (0.85, 0.83, 0.78, 1), (0.3, 0.28, 0.27, 1)
    hp = h * 0.18
    parts = [box((0, 0, hp / 2), (hx, hy, hp / 2), plinth),
             _look("box", (hx * 0.55, hy * 0.45, 0.005), (0, 0, hp + 0.005), stone),
             _look("ellipsoid", (hx * 0.32, hy * 0.25, h * 0.19), (0, 0, h * 0.56), stone),
             _look("sphere", (hx * 0.28,), (0, 0, h - hx * 0.28 - 0.01), stone),
             _rod((-0.012, 0, hp + 0.008), (-0.01, 0, h * 0.45), 0.008, 0.01, stone),
             _rod((0.012, 0, hp + 0.008), (0.01, 0, h * 0.45), 0.008, 0.01, stone),
             _rod((-hx * 0.1, 0, h * 0.68), (-hx * 0.75, 0, h * 0.9), 0.006, 0.005, stone),  # a raised arm
             _rod((hx * 0.1, 0, h * 0.68), (hx * 0.42, -0.004, h * 0.47), 0.006, 0.005, stone),
             _hidden("cylinder", (hx * 0.35, (h - hp) / 2), (0, 0, (h + hp) / 2))]
    return _model("Statue", size, parts)


@builder("Book")
def book(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    cover, pages = (0.55, 0.12, 0.15, 1), (0.95, 0.93, 0.85, 1)
    c = 0.0018
    parts = [box((0, 0, c / 2), (hx, hy, c / 2), cover, collide=False),
             box((0, 0, h - c / 2), (hx, hy, c / 2), cover, collide=False),
             box((-hx + c, 0, h / 2), (c, hy, h / 2), cover, collide=False),  # spine on -x
             box((0.001, 0, h / 2), (hx - 0.004, hy - 0.003, h / 2 - c), pages, collide=False),
             _hidden("box", (hx, hy, h / 2), (0, 0, h / 2))]
    return _model("Book", size, parts)


@builder("AlarmClock")
def alarm_clock(size):
    hy, h = size[1] / 2, size[2]
    body_rgba = (0.8, 0.15, 0.15, 1)
    feet = 0.012
    r = min(hy * 0.95, (h - feet) * 0.42)
    zc = feet + r
    parts = [cyl((0, 0, zc), r, hy * 0.6, body_rgba, euler_deg=(90, 0, 0)),
             _look("cylinder", (r * 0.85, 0.001), (0, -hy * 0.6 - 0.001, zc), WHITE, (90, 0, 0)),  # the face
             _look("box", (0.0012, 0.0006, r * 0.3), (0, -hy * 0.6 - 0.0025, zc + r * 0.28), BLACK),
             _look("box", (r * 0.45, 0.0006, 0.0012), (r * 0.43, -hy * 0.6 - 0.0025, zc), BLACK)]
    rb = min(0.016, h - zc - r * 0.6)
    for s in (-1, 1):  # twin bells on top, and the feet under them
        a = np.radians(s * 38)
        parts += [_look("sphere", (rb,), (s * (r * 0.75), 0, h - rb), body_rgba),
                  _rod((s * r * 0.45, 0, zc + r * 0.75), (s * r * 0.7, 0, h - rb), 0.002, 0.002, BLACK),
                  _rod((s * r * 0.5, 0, zc - r * 0.85), (s * (r * 0.5 + feet * np.sin(abs(a))), 0, 0.002), 0.004,
                       0.004, BLACK),
                  _hidden("box", (0.008, hy * 0.6, feet / 2), (s * r * 0.55, 0, feet / 2))]
    return _model("AlarmClock", size, parts)


@builder("CellPhone")
def cell_phone(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    parts = [_blob((hx, hy, (h - 0.0003) / 2), DARK, e_xy=0.12, e_z=(0.35, 0.35)),
             _look("box", (hx - 0.004, hy - 0.009, 0.0003), (0, 0, h - 0.0003), (0.05, 0.08, 0.14, 1)),
             _hidden("box", (hx * 0.98, hy * 0.99, h / 2), (0, 0, h / 2))]
    return _model("CellPhone", size, parts)


def _stick(size):
    """Pen and pencil share their collision: a square-section box, so neither rolls off a desk."""
    L, w, h = size
    return _hidden("box", (L / 2, w * 0.38, h * 0.42), (0, 0, h * 0.42))


@builder("Pen")
def pen(size):
    L, w, h = size
    r = min(w, h) / 2 - 0.001  # the clip rides above the barrel
    x_tip, x_body, x_cap = -L / 2, -L / 2 + 0.014, L / 2 - 0.045
    zc = r
    body = (0.1, 0.2, 0.7, 1)
    parts = [_rod((x_tip, 0, zc), (x_body, 0, zc), 0.0004, r * 0.8, STEEL),
             _rod((x_body, 0, zc), (x_cap, 0, zc), r * 0.9, r, body),
             _rod((x_cap, 0, zc), (L / 2 - 0.004, 0, zc), r, r, BLACK),
             _rod((L / 2 - 0.004, 0, zc), (L / 2, 0, zc), r * 0.6, r * 0.5, BLACK),  # the push button
             _look("box", (0.018, 0.0012, 0.0006), (x_cap + 0.022, 0, h - 0.0006), BLACK),
             _look("box", (0.0015, 0.0012, 0.0012), (L / 2 - 0.008, 0, h - 0.0015), BLACK),
             _stick(size)]
    return _model("Pen", size, parts)


@builder("Pencil")
def pencil(size):
    L, w, h = size
    rc = w / 2  # hexagon circumradius: corners point sideways, flats lie top and bottom
    ri = rc * np.cos(np.pi / 6)
    x_cone, x_lead = -L / 2 + 0.018, -L / 2 + 0.005
    hexagon = [(0, 0), (rc, 0), (rc, L / 2 - x_cone), (0, L / 2 - x_cone)]
    parts = [_lathe_along(hexagon, (x_cone, 0, ri), (1, 0, 0), (0.95, 0.78, 0.1, 1), sections=6, spin_deg=90),
             _rod((x_cone, 0, ri), (x_lead, 0, ri), ri * 0.99, ri * 0.35, (0.87, 0.7, 0.5, 1)),
             _rod((x_lead, 0, ri), (-L / 2, 0, ri), ri * 0.35, 0.0002, DARK),
             _stick((L, 2 * ri * 0.95, 2 * ri))]
    return _model("Pencil", size, parts)


@builder("CD")
def compact_disc(size):
    r, t = min(size[:2]) / 2, 0.0012
    hole, hub = r * 0.125, r * 0.37  # the hole and the clear hub ring around it
    parts = [lathe([(hub, 0), (r, 0), (r, t), (hub, t), (hub, 0)], (0.72, 0.74, 0.8, 1)),
             lathe([(hole, 0), (hub, 0), (hub, t * 0.9), (hole, t * 0.9), (hole, 0)], (0.6, 0.62, 0.66, 1)),
             _hidden("cylinder", (r, 0.0015), (0, 0, 0.0015))]
    return _model("CD", size, parts)


@builder("BasketBall")
def basketball(size):
    R = min(size) / 2
    ball = trimesh.creation.icosphere(subdivisions=3, radius=R)
    parts = [_mesh(ball.apply_translation([0, 0, R]), (0.85, 0.4, 0.12, 1)), _hidden("sphere", (R,), (0, 0, R))]
    # seams: two great circles and two side curves, tubes just proud of the (faceted) surface
    seams = [(R, (0, 0, 0), (0, 0, 0)), (R, (0, 0, 0), (90, 0, 0))]
    seams += [(np.sqrt(R ** 2 - (0.62 * R) ** 2), (s * 0.62 * R, 0, 0), (0, 90, 0)) for s in (-1, 1)]
    for rad, off, euler in seams:
        t = trimesh.creation.torus(rad - 0.0012, 0.0019, major_sections=48, minor_sections=6)
        t.apply_transform(trimesh.transformations.euler_matrix(*np.radians(euler), axes="sxyz"))
        parts.append(_mesh(t.apply_translation(np.add(off, (0, 0, R))), BLACK))
    return _model("BasketBall", size, parts)


@builder("TeddyBear")
def teddy_bear(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    fur, muzzle = (0.55, 0.35, 0.18, 1), (0.85, 0.7, 0.5, 1)
    rh = min(h * 0.19, hy * 0.8)  # head radius; the nose must stay inside the depth
    zh = h - 0.012 - rh
    ear = rh * 0.38
    parts = [Part("ellipsoid", (hx * 0.6, hy * 0.6, h * 0.28), (0, hy * 0.12, h * 0.31), rgba=fur),
             Part("sphere", (rh,), (0, hy * 0.05, zh), rgba=fur),
             _look("ellipsoid", (hx * 0.38, 0.01, h * 0.17), (0, -hy * 0.44, h * 0.3), muzzle),  # belly
             _look("ellipsoid", (rh * 0.45, rh * 0.35, rh * 0.32), (0, hy * 0.05 - rh * 0.85, zh - rh * 0.22), muzzle),
             _look("sphere", (rh * 0.13,), (0, hy * 0.05 - rh * 1.16, zh - rh * 0.12), BLACK),
             Part("ellipsoid", (0.028, 0.045, 0.028), (-hx * 0.42, -hy + 0.05, 0.028), rgba=fur),
             Part("ellipsoid", (0.028, 0.045, 0.028), (hx * 0.42, -hy + 0.05, 0.028), rgba=fur),
             _hidden("box", (hx * 0.4, hy * 0.4, 0.012), (0, hy * 0.12, 0.012))]  # it sits on its bottom
    for s in (-1, 1):
        parts += [_look("sphere", (ear,), (s * rh * 0.72, hy * 0.08, zh + rh * 0.72), fur),
                  _look("sphere", (ear * 0.6,), (s * rh * 0.72, hy * 0.08 - ear * 0.5, zh + rh * 0.72), muzzle),
                  _look("sphere", (rh * 0.09,), (s * rh * 0.33, hy * 0.05 - rh * 0.9, zh + rh * 0.18), BLACK),
                  Part("ellipsoid", (0.024, 0.024, 0.06), (s * (hx - 0.032), -hy * 0.1, h * 0.36), (s * 20, -s * 25, 0),
                       fur),
                  _look("ellipsoid", (0.02, 0.005, 0.02), (s * hx * 0.42, -hy + 0.006, 0.028), muzzle)]  # foot pads
    return _model("TeddyBear", size, parts)


@builder("BaseballBat")
def baseball_bat(size):
    L, w, h = size
    r_knob, r_handle = 0.26 * h, 0.18 * h
    # the axis dips towards the knob so the knob and the barrel's bottom line both touch the floor; the barrel's
    # radius is what keeps its raised far end inside the size box
    s = L - 0.004
    s_barrel = 0.75 * s  # where the full barrel radius begins
    c = (s - s_barrel) / (s_barrel - 0.006)
    r_barrel = min(w / 2, (h + c * r_knob) / (2 + c)) - 0.0005
    slope = (r_barrel - r_knob) / (s_barrel - 0.006)
    axis = np.array([-1.0, 0.0, slope])
    start = np.array([L / 2 - 0.002, 0, r_knob - 0.006 * slope])
    profile = [(0, 0), (r_knob * 0.8, 0), (r_knob, 0.006), (r_knob * 0.7, 0.014), (r_handle, 0.02),
               (r_handle, 0.28 * s), (r_barrel * 0.9, 0.62 * s), (r_barrel, s_barrel), (r_barrel, s - 0.012),
               (r_barrel * 0.8, s), (0, s)]
    grip = [(0, 0.014), (r_handle + 0.0012, 0.02), (r_handle + 0.0012, 0.2 * s), (0, 0.2 * s)]
    n = axis / np.linalg.norm(axis)
    x_b = start[0] + s_barrel * n[0]
    parts = [_lathe_along(profile, start, axis, WOOD), _lathe_along(grip, start, axis, BLACK),
             _along("cylinder", start + n * s_barrel, start + n * s, r_barrel),
             _along("cylinder", start + n * 0.003, start + n * s_barrel, r_handle),
             _along("cylinder", start + n * 0.001, start + n * 0.012, r_knob),
             _hidden("box", (0.05, 0.01, 0.0015), (x_b - 0.05, 0, 0.0015))]  # a flat keel: no rolling
    return _model("BaseballBat", size, parts)


# ---- bathroom -------------------------------------------------------------------------------------------------


@builder("ToiletPaper")
def toilet_paper(size):
    r, h = min(size[:2]) / 2, size[2]
    core = r * 0.38
    parts = [lathe([(core, 0), (r, 0), (r, h), (core, h), (core, 0)], WHITE, sections=32),
             lathe([(core * 0.88, 0.0005), (core, 0.0005), (core, h - 0.0005), (core * 0.88, h - 0.0005),
                    (core * 0.88, 0.0005)], (0.6, 0.45, 0.3, 1)),
             _look("cylinder", (core * 0.88, h / 2 - 0.004), (0, 0, h / 2), (0.2, 0.15, 0.1, 1)),  # the dark hole
             _hidden("cylinder", (r, h / 2), (0, 0, h / 2))]
    return _model("ToiletPaper", size, parts)


@builder("SoapBar")
def soap_bar(size):
    half = np.asarray(size) / 2
    parts = [_blob(half, (0.95, 0.78, 0.8, 1), e_xy=0.35, e_z=(0.45, 0.45)),
             _hidden("box", half * [0.92, 0.9, 1], (0, 0, half[2]))]
    return _model("SoapBar", size, parts)


@builder("SoapBottle")
def soap_bottle(size):
    r, h = min(size[:2]) / 2, size[2]
    body = (0.45, 0.72, 0.55, 1)
    z_sh, z_neck, z_head = h * 0.66, h * 0.76, h * 0.88
    parts = [lathe([(0, 0), (r - 0.004, 0), (r, 0.006), (r, z_sh), (r * 0.4, z_neck), (0, z_neck)], body, sections=32),
             lathe([(0, z_neck - 0.002), (r * 0.45, z_neck - 0.002), (r * 0.45, z_neck + 0.01), (0.005, z_neck + 0.01),
                    (0.005, z_head), (0, z_head)], WHITE),
             lathe([(0, z_head), (r * 0.38, z_head), (r * 0.38, h - 0.006), (r * 0.2, h), (0, h)], WHITE),
             _rod((0, 0, h - 0.008), (-r + 0.001, 0, h - 0.011), 0.004, 0.0035, WHITE),  # the nozzle
             _hidden("cylinder", (r, z_sh / 2), (0, 0, z_sh / 2)),
             _hidden("cylinder", (r * 0.4, (h - z_sh) / 2), (0, 0, (h + z_sh) / 2))]
    return _model("SoapBottle", size, parts)


@builder("SprayBottle")
def spray_bottle(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    body_rgba = (0.3, 0.55, 0.85, 1)
    r = min(hx * 0.78, hy)
    z_sh, z_neck, z_cap = h * 0.66, h * 0.74, h * 0.79
    bottle = trimesh.creation.revolve([(0, 0), (r - 0.004, 0), (r, 0.006), (r, z_sh), (r * 0.4, z_neck),
                                       (0, z_neck)], sections=32)
    bottle.apply_scale([hx * 0.78 / r, hy * 0.98 / r, 1])  # oval, flattened front to back
    x_front = -hx
    parts = [_mesh(bottle, body_rgba),
             cyl((0, 0, (z_neck + z_cap) / 2), r * 0.45, (z_cap - z_neck) / 2 + 0.002, WHITE, collide=False),
             # the trigger head: a block leaning back, the nozzle forward (-x), the trigger hanging under it
             box((-0.004, 0, (z_cap + h) / 2 - 0.004), (hx * 0.6, hy * 0.45, (h - z_cap) / 2 - 0.004), WHITE,
                 collide=False, euler_deg=(0, 8, 0)),
             _rod((x_front + 0.012, 0, h * 0.93), (x_front, 0, h * 0.93), 0.006, 0.005, WHITE),
             box((x_front + 0.014, 0, z_cap - 0.008), (0.004, hy * 0.3, 0.02), WHITE, collide=False,
                 euler_deg=(0, -12, 0)),
             _hidden("box", (hx * 0.78, hy * 0.95, z_sh / 2), (0, 0, z_sh / 2)),
             _hidden("box", (hx * 0.6, hy * 0.45, (h - z_sh) / 2), (-0.004, 0, (h + z_sh) / 2))]
    return _model("SprayBottle", size, parts)


@builder("Candle")
def candle(size):
    r, h = min(size[:2]) / 2, size[2]
    hc = h - 0.01  # the wick stands a centimetre above the wax
    parts = [lathe([(0, 0), (r, 0), (r, hc), (r * 0.92, hc), (r * 0.8, hc - 0.004), (0, hc - 0.004)], CREAM,
                   sections=32),
             _rod((0, 0, hc - 0.006), (0.001, 0, h), 0.0012, 0.001, BLACK),
             _hidden("cylinder", (r, hc / 2), (0, 0, hc / 2))]
    return _model("Candle", size, parts)


@builder("Cloth")
def cloth(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    t = 0.006
    # a rumpled square: gentle folds raise parts of the top
    lift = 2 * (h - t) / t  # the most a fold may raise the top, in the blob's unit heights

    def folds(u):
        ridge = (0.5 + 0.5 * np.sin(1.6 * np.pi * u[:, 0] + 0.9 * np.pi * u[:, 1])) ** 3
        return u[:, 2] + (u[:, 2] > 0) * lift * ridge * (1 - u[:, 0] ** 2) * (1 - u[:, 1] ** 2)

    body = _blob((hx, hy, t / 2), (0.3, 0.65, 0.8, 1), e_xy=0.3, e_z=(0.3, 0.5), shape_z=folds, subdiv=4)
    parts = [body, _hidden("box", (hx * 0.97, hy * 0.97, 0.0025), (0, 0, 0.0025))]
    return _model("Cloth", size, parts)


@builder("TissueBox")
def tissue_box(size):
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    hb = h * 0.72
    tissue = WHITE
    parts = [box((0, 0, hb / 2), (hx, hy, hb / 2), (0.35, 0.6, 0.65, 1)),
             _look("ellipsoid", (hx * 0.4, hy * 0.3, 0.004), (0, 0, hb), (0.25, 0.45, 0.5, 1)),  # the slot
             _look("ellipsoid", (hx * 0.28, hy * 0.22, (h - hb) * 0.55), (0, 0, hb + (h - hb) * 0.35), tissue),
             _look("box", (hx * 0.22, 0.0008, (h - hb) / 2 - 0.002), (0.01, 0, (h + hb) / 2), tissue, (10, 0, 8)),
             _look("box", (hx * 0.18, 0.0008, (h - hb) / 2 - 0.004), (-0.015, 0.004, (h + hb) / 2 - 0.002), tissue,
                   (-15, 0, -12))]
    return _model("TissueBox", size, parts)


def _towel(name, size, colours):
    """An inverted U of cloth: two panels hanging from a fold whose inside top, at size z, rests on a bar."""
    hx, hy, h = size[0] / 2, size[1] / 2, size[2]
    t = TOWEL_CLOTH_M
    rf = hy - t / 2  # centreline radius of the fold
    zf = h + t / 2 - rf  # fold centre height, where the panels begin
    main, stripe = colours
    a = np.linspace(0, np.pi, 17)
    arc = np.c_[np.zeros_like(a), rf * np.cos(a), zf + rf * np.sin(a)]
    rect = [(-t / 2, -hx), (t / 2, -hx), (t / 2, hx), (-t / 2, hx)]
    parts = [_sweep(arc, (1, 0, 0), rect, main), _hidden("box", (hx, hy, t / 2), (0, 0, h + t / 2))]
    for s in (-1, 1):
        y = s * rf
        parts += [_look("box", (hx, t / 2, (zf - 0.1 * h) / 2), (0, y, (zf + 0.1 * h) / 2), main),
                  _look("box", (hx, t / 2, 0.03 * h), (0, y, 0.07 * h), stripe),
                  _look("box", (hx, t / 2, 0.02 * h), (0, y, 0.02 * h), main),
                  _hidden("box", (hx, t / 2, zf / 2), (0, y, zf / 2))]
    return _model(name, size, parts)


@builder("Towel")
def towel(size):
    return _towel("Towel", size, ((0.85, 0.85, 0.8, 1), (0.3, 0.45, 0.7, 1)))


@builder("HandTowel")
def hand_towel(size):
    return _towel("HandTowel", size, ((0.55, 0.75, 0.7, 1), (0.9, 0.9, 0.88, 1)))
