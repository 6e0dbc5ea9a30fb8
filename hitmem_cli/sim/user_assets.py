"""Users' own MJCF furniture in a scene: ``furniture: [{id, category, asset: cabinet.xml, pos, yaw_deg}]``.

The file is parsed with ``dm_control.mjcf`` and attached into the scene model like a built-in asset (its names
scoped by the furniture id). Its conventions (README "Bring your own assets"):

- **Frame**: origin at the centre of its footprint on the floor, z up, its front (doors, the side a person uses)
  facing -y, as every built-in asset; ``yaw_deg`` turns it. Its geoms' bounding box gives its footprint and height,
  and must be centred on the origin within 5 cm.
- **Receptacle surfaces**: box sites named ``surface_<name>``, level (not rotated against the asset) on a named
  body (a drawer's moves with it): the site's bottom face is where objects rest, its x / y half sizes the usable
  area, its height the tallest object that fits. Their kind is the category's (``on``, ``in`` or ``basin``). The
  YAML may list the sites to use (``surfaces: [surface_shelf]``) instead of every ``surface_*`` site.
- **Openable joints**: every named hinge (radians) or slide (metres) joint is a door, drawer or lid, closed at 0
  and open at the end of its range farthest from 0; ``joints: {door: -1.2}`` in the YAML picks the joints and their
  open values instead. A category that opens needs one; one that does not takes none.
- Geoms in group 3 are collision-only and hidden from the cameras, as the built-in assets' are; a jointed body
  with no group-3 geom and no ``inertial`` gets a small one (the scene takes inertia from group 3 only). A file in
  degrees (MJCF's default ``compiler angle``) has its hinge ranges, ``euler`` and ``axisangle`` turned to radians,
  the scene's unit.

Every problem is one :class:`SceneError` line naming the scene file, the furniture entry and the asset file.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
from dm_control import mjcf
from scipy.spatial.transform import Rotation

from ..vocabulary import CATEGORIES
from .mjcf import compile_root
from .spec import FurnitureSpec, SceneError

SURFACE_PREFIX = "surface_"
CENTRE_TOL_M = 0.05  # a handle may stand proud of the front; the 0.25 m grid does not see 5 cm
_HIDDEN_GROUP = 3


@dataclass
class UserAsset:
    """A parsed, checked user asset: its MJCF model (named by the furniture id) and what the catalog needs, with
    body, joint and surface names as they are once attached (``<id>/...``; the base body is ``<id>/``)."""

    root: mjcf.RootElement
    size_m: tuple[float, float, float]
    bodies: dict[str, tuple[float, float, float]] = field(default_factory=dict)  # closed pose in the asset frame
    surfaces: list[tuple[str, str, tuple[float, float, float], tuple[float, float], float]] = field(
        default_factory=list)  # (name, body, centre in the body frame, half extents, clearance)
    joints: list[tuple[str, float, str]] = field(default_factory=list)  # (joint, open value, link body)


def asset_path(scene_source: str, asset: str) -> Path:
    """``asset`` as a path: absolute, or relative to the scene file's folder."""
    p = Path(asset).expanduser()
    return p if p.is_absolute() else Path(scene_source).parent / p


def load_user_asset(spec_source: str, index: int, f: FurnitureSpec) -> UserAsset:
    """Parse and check ``f.asset`` for furniture entry ``index`` of the scene file ``spec_source``."""
    path = asset_path(spec_source, f.asset)
    where = f"{spec_source}: furniture[{index}] ({f.id}).asset"

    def fail(msg: str):
        raise SceneError(f"{where}: {path}: {msg}")

    if not path.is_file():
        raise SceneError(f"{where}: no such file {path}")
    try:
        root = mjcf.from_path(str(path))
    except Exception as e:  # lxml's and dm_control's parse errors
        fail(f"not a loadable MJCF model ({' '.join(str(e).split())})")
    for tag in ("actuator", "sensor", "tendon", "equality", "contact"):
        if getattr(root, tag).all_children():
            fail(f"has {tag} elements; an asset is bodies, geoms, joints and sites")
    if any(j.tag == "freejoint" or j.type == "free" for j in root.find_all("joint")):
        fail("has a free joint; furniture stands still (carried objects are built in)")
    _to_radians(root)
    root.model = f.id
    info = CATEGORIES[f.category]
    bodies = root.find_all("body")
    if any(not b.name and (b.joint or b.site) for b in bodies):
        fail("a body with a joint or a site needs a name")
    joints = _joints(root, f, fail)
    if info.openable and not joints:
        fail(f"{f.category} opens: give the asset a named hinge or slide joint (or list one under 'joints')")
    if not info.openable and joints:
        fail(f"{f.category} does not open: its joints {sorted(joints)} would not be used; choose an openable "
             "category or remove them")
    for b in bodies:
        if b.joint and b.inertial is None and not any(g.group == _HIDDEN_GROUP for g in b.geom):
            b.add("inertial", pos=[0, 0, 0], mass=0.5, diaginertia=[0.01, 0.01, 0.01])
    try:
        model = compile_root(root)
    except Exception as e:
        fail(f"does not compile: {'; '.join(str(e).splitlines())}")
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    lo, hi = _bounds(model, data)
    if lo is None:
        fail("has no geoms")
    centre = (lo[:2] + hi[:2]) / 2
    if np.abs(centre).max() > CENTRE_TOL_M or lo[2] < -CENTRE_TOL_M:
        fail(f"its footprint is centred at ({centre[0]:.3f}, {centre[1]:.3f}) with its bottom at {lo[2]:.3f} m; "
             "put the origin at the centre of its footprint on the floor")
    out = UserAsset(root, (float(hi[0] - lo[0]), float(hi[1] - lo[1]), float(hi[2])))

    def body_of(el) -> str:
        b = el.parent
        return f"{f.id}/" if b.tag == "worldbody" else f"{f.id}/{b.name}"

    out.bodies[f"{f.id}/"] = (0.0, 0.0, 0.0)
    for b in bodies:  # the named ones: surfaces and joints sit on named bodies
        if b.name:
            bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, b.name)
            out.bodies[f"{f.id}/{b.name}"] = tuple(float(v) for v in data.xpos[bid])
    for site in _surface_sites(root, f, fail):
        sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site.name)
        body = body_of(site)
        bid = model.site_bodyid[sid]
        if not np.allclose(data.xquat[bid], [1, 0, 0, 0], atol=1e-6) or \
                not np.allclose(model.site_quat[sid], [1, 0, 0, 0], atol=1e-6):
            fail(f"site '{site.name}': a surface must be level and square to the asset (no rotation)")
        if model.site_type[sid] != mujoco.mjtGeom.mjGEOM_BOX:
            fail(f"site '{site.name}': a surface is a box site (its bottom face, half sizes and height)")
        hx, hy, hz = (float(v) for v in model.site_size[sid])
        pos = model.site_pos[sid]
        name = site.name[len(SURFACE_PREFIX):] if site.name.startswith(SURFACE_PREFIX) else site.name
        out.surfaces.append((name, body, (float(pos[0]), float(pos[1]), float(pos[2] - hz)), (hx, hy), 2 * hz))
    if info.receptacle is not None and not out.surfaces:
        fail(f"{f.category} is a receptacle: give the asset a box site named {SURFACE_PREFIX}<name>")
    out.joints = [(f"{f.id}/{name}", value, body_of(j)) for name, (j, value) in joints.items()]
    return out


def _joints(root, f: FurnitureSpec, fail) -> dict[str, tuple[object, float]]:
    """The openable joints by name, each with its open value (the YAML's, else its range's far end)."""
    named = {j.name: j for j in root.find_all("joint") if j.name}
    if f.joints is not None:
        missing = [n for n in f.joints if n not in named]
        if missing:
            fail(f"joints: no joint '{missing[0]}' (the asset's named joints: {sorted(named) or 'none'})")
        chosen = {n: named[n] for n in f.joints}
    else:
        chosen = {n: j for n, j in named.items() if (j.type or "hinge") in ("hinge", "slide")}
    out = {}
    for name, j in chosen.items():
        kind = j.type or "hinge"
        if kind not in ("hinge", "slide"):
            fail(f"joint '{name}' is a {kind} joint; a door, drawer or lid is a hinge or a slide")
        lo, hi = (float(v) for v in (j.range if j.range is not None else (0.0, 0.0)))
        if f.joints is not None:
            value = float(f.joints[name])
            if not (min(lo, 0.0) <= value <= max(hi, 0.0)) or value == 0:
                fail(f"joint '{name}': open value {value} is not a non-zero value in its range [{lo}, {hi}]")
        else:
            value = hi if abs(hi) >= abs(lo) else lo
        if not lo <= 0.0 <= hi or value == 0.0:
            fail(f"joint '{name}' does not open: its range [{lo:g}, {hi:g}] must contain 0 (closed) and another "
                 "value")
        out[name] = (j, value)
    return out


def _surface_sites(root, f: FurnitureSpec, fail) -> list:
    sites = {s.name: s for s in root.find_all("site") if s.name}
    if f.surfaces is None:
        return [s for n, s in sites.items() if n.startswith(SURFACE_PREFIX)]
    missing = [n for n in f.surfaces if n not in sites]
    if missing:
        fail(f"surfaces: no site '{missing[0]}' (the asset's named sites: {sorted(sites) or 'none'})")
    return [sites[n] for n in f.surfaces]


def _bounds(model: mujoco.MjModel, data: mujoco.MjData):
    """World-frame min and max corners of every geom's bounding box (None, None without geoms)."""
    corners = []
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    for g in range(model.ngeom):
        c, half = model.geom_aabb[g, :3], model.geom_aabb[g, 3:]
        local = c + signs * half
        corners.append(data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T)
    if not corners:
        return None, None
    pts = np.concatenate(corners)
    return pts.min(axis=0), pts.max(axis=0)


def _to_radians(root: mjcf.RootElement) -> None:
    """A model in degrees (``compiler angle`` unset or ``degree``) -> the same model in radians: hinge joints'
    ``range`` / ``ref`` / ``springref`` (elements and default classes) scaled, ``euler`` and ``axisangle`` turned
    into ``quat`` (by ``compiler eulerseq``)."""
    if (root.compiler.angle or "degree") == "radian":
        return
    k = np.pi / 180
    seq = root.compiler.eulerseq or "xyz"
    # MuJoCo: lower case = axes that move with the frame (scipy's upper case, intrinsic), upper case = fixed axes
    scipy_seq = "".join(c.upper() if c.islower() else c.lower() for c in seq)
    for j in [*root.find_all("joint"), *(d.joint for d in root.find_all("default") if d.joint is not None)]:
        if (j.type or "hinge") == "hinge":
            for attr in ("range", "ref", "springref"):
                v = getattr(j, attr)
                if v is not None:
                    setattr(j, attr, np.asarray(v, dtype=float) * k)
    inertials = [b.inertial for b in root.find_all("body") if b.inertial is not None]
    for el in [*(e for tag in ("body", "geom", "site", "camera", "light") for e in root.find_all(tag)), *inertials]:
        euler, aa = getattr(el, "euler", None), getattr(el, "axisangle", None)
        if euler is not None:
            el.euler = None
            el.quat = Rotation.from_euler(scipy_seq, np.asarray(euler, float) * k).as_quat(scalar_first=True)
        if aa is not None:
            axis = np.asarray(aa[:3], float)
            el.axisangle = None
            el.quat = Rotation.from_rotvec(axis / np.linalg.norm(axis) * aa[3] * k).as_quat(scalar_first=True)
    root.compiler.angle = "radian"
