"""Scene spec -> MuJoCo model, with the catalog that maps every geom to an object.

``build_scene`` lays out structure (floors, walls with door openings), furniture (fixed bodies, jointed doors and
drawers), carried objects (free bodies placed on a free spot of their receptacle's surface), the two agents
(kinematic mocap bodies: the ego robot with its camera, the human proxy) and lights, compiles the model and
checks the geometry: furniture inside its room and clear of walls and of each other, spawns free, everything
reachable. The catalog is ground truth (id, category, role, receptacle kind, surfaces) and stays in ``sim/``.
"""

from __future__ import annotations

import pickle
import zlib
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
from dm_control import mjcf

from ..vocabulary import CATEGORIES, CategoryInfo
from .assets import AssetModel, build
from .furniture import WALL_HUNG
from .mjcf import VISUAL_GROUP, AddedAsset, attach, attach_asset, compile_root, new_root
from .navigation import OccupancyGrid, Rect
from .spec import SceneError, SceneSpec, load_scene_file, resolve_scene
from .user_assets import UserAsset, load_user_asset

WALL_T = 0.1
DOOR_HEIGHT = 2.1
INTERACT_M = 1.5
AGENT_RADIUS_M = 0.2
EGO_CAMERA = "ego/camera"
EGO_CAMERA_HEIGHT = 1.5
AGENT_GROUP_EGO = 2  # the ego's own body: hidden from its camera
CEILING_GROUP = 5
_FLOOR_RGBA = {"kitchen": (0.78, 0.76, 0.7, 1), "living_room": (0.62, 0.47, 0.33, 1),
               "bedroom": (0.7, 0.6, 0.5, 1), "bathroom": (0.85, 0.87, 0.9, 1), "corridor": (0.55, 0.45, 0.36, 1)}
_WALL_RGBA = {"kitchen": (0.93, 0.9, 0.82, 1), "living_room": (0.86, 0.82, 0.74, 1),
              "bedroom": (0.78, 0.82, 0.88, 1), "bathroom": (0.8, 0.88, 0.86, 1), "corridor": (0.9, 0.88, 0.84, 1)}


@dataclass(frozen=True)
class SurfaceRef:
    """A receptacle surface: on body ``body`` (a MuJoCo body name), a rectangle in that body's frame."""

    obj: str
    name: str
    kind: str
    body: str
    center: tuple[float, float, float]
    half_extent_m: tuple[float, float]
    clearance_m: float


@dataclass
class CatalogEntry:
    """Ground truth about one object in a scene."""

    id: str
    info: CategoryInfo
    body: str
    room: str = ""
    geoms: list[int] = field(default_factory=list)
    joints: list[tuple[str, float, str]] = field(default_factory=list)  # (joint, open value, link body) per door
    surfaces: list[SurfaceRef] = field(default_factory=list)
    size_m: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def category(self) -> str:
        return self.info.name

    @property
    def role(self) -> str:
        return self.info.role


class Catalog:
    """Every object of a scene, and the geom -> object map (``geom_object[g]`` is an index into ``ids``)."""

    def __init__(self, entries: list[CatalogEntry], ngeom: int):
        self.entries = {e.id: e for e in entries}
        self.ids = [e.id for e in entries]
        self.index = {i: k for k, i in enumerate(self.ids)}
        self.geom_object = np.full(ngeom + 1, -1, dtype=np.int32)  # +1: index -1 (background) maps to -1
        for k, e in enumerate(entries):
            self.geom_object[e.geoms] = k

    def __getitem__(self, obj_id: str) -> CatalogEntry:
        return self.entries[obj_id]

    def __contains__(self, obj_id: str) -> bool:
        return obj_id in self.entries

    def of_role(self, role: str) -> list[CatalogEntry]:
        return [e for e in self.entries.values() if e.role == role]

    def object_of_geom(self, geom_id: int) -> str | None:
        k = self.geom_object[geom_id] if geom_id >= 0 else -1
        return self.ids[k] if k >= 0 else None


@dataclass
class Scene:
    """A compiled scene: the spec it came from, the composed MJCF model (``dm_control.mjcf``; kept only when asked
    for: its Python tree is about 60 MB in an 8-room house) and the MuJoCo model compiled from it, its catalog and
    navigation grid."""

    spec: SceneSpec
    mjcf_model: mjcf.RootElement | None
    model: mujoco.MjModel
    catalog: Catalog
    grid: OccupancyGrid
    parents: dict[str, str]  # carried object -> the receptacle it starts on/in
    parent_surface: dict[str, str]  # carried object -> surface name
    fixtures: dict[tuple[str, str], list[Rect]]  # (receptacle, surface) -> footprints of furniture standing on it

    @property
    def name(self) -> str:
        return self.spec.name

    def to_xml(self) -> str:
        if self.mjcf_model is None:
            raise ValueError(f"{self.name}: built without its MJCF model (build_scene(..., keep_mjcf=True))")
        return self.mjcf_model.to_xml_string()

    def floor_m2(self) -> float:
        """The floor the ego can stand on: grid points reachable from ego_spawn, 0.25 m x 0.25 m each."""
        grid = self.grid
        return len(grid.reachable(grid.cell_of(*self.spec.ego_spawn[:2]))) * grid.step_m ** 2


# ---- geometry helpers -------------------------------------------------------------------------------------------


def _rot(yaw_deg: float) -> np.ndarray:
    a = np.radians(yaw_deg)
    return np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])


def half_extents(hx: float, hy: float, yaw_deg: float) -> tuple[float, float]:
    """Axis-aligned half extents of a rectangle turned by a multiple of 90 degrees."""
    return (hy, hx) if int(round(yaw_deg / 90.0)) % 2 else (hx, hy)


def footprint(pos, size, yaw_deg) -> Rect:
    """World rectangle covered by an item of ``size`` (x, y, ...) at ``pos`` turned by ``yaw_deg``."""
    hx, hy = half_extents(size[0] / 2, size[1] / 2, yaw_deg)
    return Rect(pos[0] - hx, pos[1] - hy, pos[0] + hx, pos[1] + hy)


def rest_height(surface_z: float, receptacle: str, obj: str, obj_height: float) -> float:
    """Height of an object's origin (its bottom) resting on a surface; towels hang over a bar instead."""
    return surface_z - obj_height if (receptacle, obj) in HANGING else surface_z + 0.002


def _overlap(a: Rect, b: Rect, tol: float = 0.0) -> bool:
    return a.xmin < b.xmax - tol and b.xmin < a.xmax - tol and a.ymin < b.ymax - tol and b.ymin < a.ymax - tol


def _wall_segments(spec: SceneSpec) -> tuple[list[tuple[str, float, float, float]], list[str]]:
    """Merged wall lines minus door openings, as (axis, fixed coordinate, start, end) with axis 'x' running along
    x, and the axis of the wall each door was cut into."""
    lines: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for r in spec.rooms:
        (x0, y0), (x1, y1) = r.min, r.max
        for key, iv in ((("x", y0), (x0, x1)), (("x", y1), (x0, x1)), (("y", x0), (y0, y1)), (("y", x1), (y0, y1))):
            lines.setdefault((key[0], round(key[1], 3)), []).append(iv)
    merged: dict[tuple[str, float], list[list[float]]] = {}
    for key, ivs in lines.items():
        out: list[list[float]] = []
        for a, b in sorted(ivs):
            if out and a <= out[-1][1] + 1e-6:
                out[-1][1] = max(out[-1][1], b)
            else:
                out.append([a, b])
        merged[key] = out
    door_axes = []
    for i, d in enumerate(spec.doors):
        hit = False
        for (axis, c), ivs in merged.items():
            along, across = (d.at[0], d.at[1]) if axis == "x" else (d.at[1], d.at[0])
            if abs(across - c) > WALL_T / 2 + 1e-6:
                continue
            for iv in list(ivs):
                if iv[0] + d.width_m / 2 <= along <= iv[1] - d.width_m / 2:
                    ivs.remove(iv)
                    ivs.extend([[iv[0], along - d.width_m / 2], [along + d.width_m / 2, iv[1]]])
                    hit = True
                    door_axes.append(axis)
                    break
            if hit:
                break
        if not hit:
            raise SceneError(f"{spec.source}: doors[{i}].at: {d.at} is not on a wall with room for a "
                             f"{d.width_m} m opening")
    segments = [(axis, c, a, b) for (axis, c), ivs in sorted(merged.items()) for a, b in sorted(ivs) if b - a > 1e-6]
    return segments, door_axes


def room_at(spec: SceneSpec, x: float, y: float) -> str:
    """Name of the room whose rectangle contains (x, y), or '' outside every room."""
    for r in spec.rooms:
        if r.min[0] <= x <= r.max[0] and r.min[1] <= y <= r.max[1]:
            return r.name
    return ""


# ---- building -----------------------------------------------------------------------------------------------


def _slab(root: mjcf.RootElement, name: str, **geom) -> None:
    """A structure piece: body ``name`` in the world with one box geom of the same name."""
    root.worldbody.add("body", name=name).add("geom", name=name, type="box", **geom)


def _add_structure(spec: SceneSpec, root: mjcf.RootElement, walls, door_axes) -> list[CatalogEntry]:
    entries = []
    for r in spec.rooms:
        (x0, y0), (x1, y1) = r.min, r.max
        name = f"floor_{r.name}"
        _slab(root, name, pos=[(x0 + x1) / 2, (y0 + y1) / 2, -0.01],
              size=[(x1 - x0) / 2 + WALL_T / 2, (y1 - y0) / 2 + WALL_T / 2, 0.01],
              rgba=list(r.floor_rgba or _FLOOR_RGBA[r.type]), group=VISUAL_GROUP)
        entries.append(CatalogEntry(name, CATEGORIES["Floor"], name, room=r.name))
        name = f"ceiling_{r.name}"  # group 5: seen by the ego camera, hidden from overview cameras
        _slab(root, name, pos=[(x0 + x1) / 2, (y0 + y1) / 2, spec.wall_height_m + 0.01],
              size=[(x1 - x0) / 2 + WALL_T / 2, (y1 - y0) / 2 + WALL_T / 2, 0.01],
              rgba=[0.96, 0.96, 0.95, 1], group=CEILING_GROUP, contype=0, conaffinity=0)
        entries.append(CatalogEntry(name, CATEGORIES["Ceiling"], name, room=r.name))
    h = spec.wall_height_m
    for k, (axis, c, a, b) in enumerate(walls):
        name = f"wall_{k}"
        mid, half = (a + b) / 2, (b - a) / 2 + WALL_T / 2
        if axis == "x":
            pos, size, probe = [mid, c, h / 2], [half, WALL_T / 2, h / 2], (mid, c + 0.01)
        else:
            pos, size, probe = [c, mid, h / 2], [WALL_T / 2, half, h / 2], (c + 0.01, mid)
        room = room_at(spec, *probe) or room_at(spec, probe[0] - 0.02, probe[1] - 0.02)
        rtype = next((r.type for r in spec.rooms if r.name == room), "living_room")
        rgba = next((r.wall_rgba for r in spec.rooms if r.name == room and r.wall_rgba), _WALL_RGBA[rtype])
        _slab(root, name, pos=pos, size=size, rgba=list(rgba), group=VISUAL_GROUP)
        entries.append(CatalogEntry(name, CATEGORIES["Wall"], name, room=room))
    for k, (d, axis) in enumerate(zip(spec.doors, door_axes, strict=True)):  # lintel above each opening
        half = [d.width_m / 2, WALL_T / 2] if axis == "x" else [WALL_T / 2, d.width_m / 2]
        name = f"lintel_{k}"
        _slab(root, name, pos=[d.at[0], d.at[1], (DOOR_HEIGHT + h) / 2], size=[*half, (h - DOOR_HEIGHT) / 2],
              rgba=list(_WALL_RGBA["living_room"]), group=VISUAL_GROUP)
        entries.append(CatalogEntry(name, CATEGORIES["Wall"], name, room=room_at(spec, *d.at)))
    return entries


def _placed(pos, yaw_deg: float, rel) -> np.ndarray:
    """World position of a point at ``rel`` in the frame of an asset placed at ``pos`` turned by ``yaw_deg``."""
    return np.asarray(pos, dtype=float) + np.append(_rot(yaw_deg) @ np.array(rel[:2]), rel[2])


def _surface_refs(obj_id: str, model: AssetModel, added: AddedAsset) -> list[SurfaceRef]:
    refs = []
    for link, s in model.surfaces():
        body = added.body if link is model.base else f"{obj_id}/{link.name}"
        refs.append(SurfaceRef(obj_id, s.name, s.kind, body, tuple(s.center), tuple(s.half_extent_m), s.clearance_m))
    return refs


def _surface_world(ref: SurfaceRef, body_pose: dict[str, tuple[np.ndarray, float]]):
    """World centre (x, y, z) and half extents of a surface, from the static layout (closed joints)."""
    pos, yaw = body_pose[ref.body]
    c = _placed(pos, yaw, ref.center)
    return c, half_extents(*ref.half_extent_m, yaw)


def _free_spot(center, half, obj_half, taken: list[Rect], prefer) -> tuple[float, float] | None:
    """First point on a 2 cm lattice over the surface, nearest ``prefer``, where the object's footprint is free."""
    axes = []
    for k in range(2):
        room = half[k] - obj_half[k]
        if room <= 0:
            axes.append(np.array([center[k]]))
        else:
            n = int(room / 0.02)
            axes.append(center[k] + np.arange(-n, n + 1) * 0.02)
    xs, ys = np.meshgrid(axes[0], axes[1], indexing="ij")
    pts = np.stack([xs.ravel(), ys.ravel()], axis=1)
    order = np.lexsort((pts[:, 1], pts[:, 0], np.round(np.hypot(pts[:, 0] - prefer[0], pts[:, 1] - prefer[1]), 4)))
    for x, y in pts[order]:
        fp = Rect(x - obj_half[0], y - obj_half[1], x + obj_half[0], y + obj_half[1])
        if not any(_overlap(fp, t, tol=-0.01) for t in taken):
            return float(x), float(y)
    return None


HANGING = {("TowelHolder", "Towel"), ("TowelHolder", "HandTowel")}  # draped over the bar, below its top


def _add_agents(spec: SceneSpec, root: mjcf.RootElement) -> list[CatalogEntry]:
    """The ego robot (model ``ego``: base, mast, head and the camera ``ego/camera``) and the human proxy (model
    ``human``), each attached as a kinematic mocap body at its spawn."""
    from scipy.spatial.transform import Rotation

    ego = mjcf.RootElement(model="ego")
    g = dict(group=AGENT_GROUP_EGO, contype=0, conaffinity=0)
    ego.worldbody.add("geom", name="base", type="cylinder", size=[0.2, 0.12, 0], pos=[0, 0, 0.14],
                      rgba=[0.25, 0.27, 0.3, 1], **g)
    ego.worldbody.add("geom", name="mast", type="box", size=[0.04, 0.04, 0.65], pos=[-0.08, 0, 0.9],
                      rgba=[0.7, 0.7, 0.72, 1], **g)
    ego.worldbody.add("geom", name="head", type="box", size=[0.06, 0.1, 0.05], pos=[-0.06, 0, 1.5],
                      rgba=[0.2, 0.5, 0.8, 1], **g)
    r0 = np.array([[0, 0, -1], [-1, 0, 0], [0, 1, 0]], dtype=float)  # camera looks along body +x, y up
    q = Rotation.from_matrix(r0).as_quat(scalar_first=True)
    ego.worldbody.add("camera", name=EGO_CAMERA.split("/")[1], pos=[0.02, 0, EGO_CAMERA_HEIGHT], quat=list(q),
                      fovy=90.0)
    human = mjcf.RootElement(model="human")
    skin, shirt, pants = [0.87, 0.7, 0.58, 1], [0.2, 0.45, 0.7, 1], [0.2, 0.2, 0.28, 1]
    hg = dict(group=1, contype=0, conaffinity=0)
    for side in (-1, 1):
        human.worldbody.add("geom", name=f"leg{side}", type="capsule",
                            fromto=[0, 0.09 * side, 0.06, 0, 0.09 * side, 0.85], size=[0.065, 0, 0], rgba=pants, **hg)
        human.worldbody.add("geom", name=f"arm{side}", type="capsule",
                            fromto=[0, 0.22 * side, 1.42, 0.05, 0.25 * side, 0.9], size=[0.045, 0, 0], rgba=shirt,
                            **hg)
    human.worldbody.add("geom", name="torso", type="capsule", fromto=[0, 0, 0.95, 0, 0, 1.38], size=[0.17, 0, 0],
                        rgba=shirt, **hg)
    human.worldbody.add("geom", name="head", type="sphere", pos=[0, 0, 1.6], size=[0.11, 0, 0], rgba=skin, **hg)
    for model, (x, y, heading) in ((ego, spec.ego_spawn), (human, spec.human_spawn)):
        attach(root, model, (x, y, 0), heading).mocap = True
    return [CatalogEntry("ego", CATEGORIES["Robot"], "ego/"), CatalogEntry("human", CATEGORIES["Human"], "human/")]


def build_scene(spec: SceneSpec, *, keep_mjcf: bool = False) -> Scene:
    """Compile a validated spec; geometric problems raise SceneError naming the file and the field. ``keep_mjcf``:
    keep the composed ``mjcf.RootElement`` in the scene (to export it)."""
    src = spec.source
    root = new_root(spec.name)
    walls, door_axes = _wall_segments(spec)
    entries = _add_structure(spec, root, walls, door_axes)
    for i, light in enumerate(spec.lights or _default_lights(spec)):
        root.worldbody.add("light", name=f"light_{i}", pos=list(light.pos), dir=[0, 0, -1], castshadow=False,
                           diffuse=list(light.diffuse), specular=[0.1, 0.1, 0.1])

    body_pose: dict[str, tuple[np.ndarray, float]] = {}  # by body name (an object's base body: "<id>/")
    models: dict[str, AssetModel] = {}
    surfaces: dict[str, list[SurfaceRef]] = {}
    footprints: dict[str, Rect] = {}
    added_all: dict[str, AddedAsset] = {}
    fixtures: dict[tuple[str, str], list[Rect]] = {}  # (receptacle, surface) -> footprints of furniture on it
    users: dict[str, UserAsset] = {}  # furniture from users' MJCF files (``user_assets.py``)
    room_rects = {r.name: Rect(r.min[0], r.min[1], r.max[0], r.max[1]) for r in spec.rooms}

    def register(obj_id, model, added, pos, yaw):
        models[obj_id] = model
        added_all[obj_id] = added
        body_pose[added.body] = (np.asarray(pos, dtype=float), yaw)
        for link in model.links[1:]:
            body_pose[f"{obj_id}/{link.name}"] = (_placed(pos, yaw, link.pos), yaw)
        surfaces[obj_id] = _surface_refs(obj_id, model, added)

    def register_user(obj_id, user: UserAsset, pos, yaw, kind):
        users[obj_id] = user
        for body, rel in user.bodies.items():
            body_pose[body] = (_placed(pos, yaw, rel), yaw)
        surfaces[obj_id] = [SurfaceRef(obj_id, name, kind, body, centre, half, clearance)
                            for name, body, centre, half, clearance in user.surfaces]

    order = sorted(range(len(spec.furniture)), key=lambda i: spec.furniture[i].on is not None)
    for i in order:
        f = spec.furniture[i]
        field_ = f"{src}: furniture[{i}] ({f.id})"
        user = load_user_asset(src, i, f) if f.asset is not None else None
        model = build(f.category, f.size_m) if user is None else None
        size = model.size_m if user is None else user.size_m
        fp = footprint(f.pos, size, f.yaw_deg)
        z = 0.0
        if f.on is not None:
            base = next((s for s in surfaces.get(f.on, []) if s.kind == "on"), None)
            if base is None:
                raise SceneError(f"{field_}.on: '{f.on}' has no top to stand on")
            c, half = _surface_world(base, body_pose)
            top = Rect(c[0] - half[0], c[1] - half[1], c[0] + half[0], c[1] + half[1])
            if not _inside(fp, top, -0.05):
                raise SceneError(f"{field_}.pos: footprint {_fmt(fp)} does not fit on the top of '{f.on}'")
            for other in fixtures.get((f.on, base.name), []):
                if _overlap(fp, other, tol=0.01):
                    raise SceneError(f"{field_}.pos: footprint {_fmt(fp)} overlaps another item on '{f.on}'")
            fixtures.setdefault((f.on, base.name), []).append(fp)  # objects must not be placed into it
            z = float(c[2])
        elif f.category in WALL_HUNG:  # hangs above whatever stands below it: only the wall matters
            if not any(_inside(fp, room_rects[r.name], -WALL_T / 2) for r in spec.rooms):
                raise SceneError(f"{field_}.pos: footprint {_fmt(fp)} lies outside every room")
        else:
            inside = [r for r in spec.rooms if _inside(fp, room_rects[r.name], WALL_T / 2)]
            if not inside:
                raise SceneError(f"{field_}.pos: footprint {_fmt(fp)} overlaps a wall or lies outside every room")
            for j, other in footprints.items():
                if _overlap(fp, other, tol=0.01):
                    raise SceneError(f"{field_}.pos: footprint {_fmt(fp)} overlaps furniture '{j}'")
            footprints[f.id] = fp
        if user is None:
            added = attach_asset(root, model, f.id, (f.pos[0], f.pos[1], z), f.yaw_deg)
            register(f.id, model, added, (f.pos[0], f.pos[1], z), f.yaw_deg)
        else:
            attach(root, user.root, (f.pos[0], f.pos[1], z), f.yaw_deg)
            register_user(f.id, user, (f.pos[0], f.pos[1], z), f.yaw_deg, CATEGORIES[f.category].receptacle)
        entries.append(CatalogEntry(f.id, CATEGORIES[f.category], f"{f.id}/", room=room_at(spec, *f.pos),
                                    size_m=size))

    parents, parent_surface = _place_objects(spec, root, surfaces, body_pose, register, entries, fixtures)
    entries += _add_agents(spec, root)

    try:
        model = compile_root(root)
    except Exception as e:  # MuJoCo's compiler error names the element on a second line
        raise SceneError(f"{src}: compile: {'; '.join(str(e).splitlines())}") from None
    _fill_catalog(model, entries, models, added_all, surfaces, users)
    catalog = Catalog(entries, model.ngeom)
    grid = _grid(spec, footprints, door_axes)
    scene = Scene(spec, root if keep_mjcf else None, model, catalog, grid, parents, parent_surface, fixtures)
    _check_reachability(scene)
    return scene


def _place_objects(spec, root, surfaces, body_pose, register, entries, fixtures):
    src = spec.source
    done: set[str] = {f.id for f in spec.furniture}
    taken: dict[tuple[str, str], list[Rect]] = {k: list(v) for k, v in fixtures.items()}
    parents: dict[str, str] = {}
    parent_surface: dict[str, str] = {}
    pending = list(range(len(spec.objects)))
    while pending:
        ready = [i for i in pending if spec.objects[i].receptacle in done]
        if not ready:
            i = pending[0]
            raise SceneError(f"{src}: objects[{i}] ({spec.objects[i].id}): receptacles form a cycle")
        for i in ready:
            pending.remove(i)
            o = spec.objects[i]
            key = "on" if o.on else "in"
            field_ = f"{src}: objects[{i}] ({o.id})"
            model = build(o.category)
            rec = spec.item(o.receptacle)
            refs = [s for s in surfaces[o.receptacle] if (s.kind == "on") == (key == "on")]
            if o.surface is not None:
                refs = [s for s in refs if s.name == o.surface]
                if not refs:
                    names = [s.name for s in surfaces[o.receptacle]]
                    raise SceneError(f"{field_}.surface: '{o.receptacle}' has no surface '{o.surface}' (has {names})")
            yaw = (body_pose[f"{o.receptacle}/"][1] + o.yaw_deg) % 360
            obj_half = half_extents(model.size_m[0] / 2, model.size_m[1] / 2, yaw)
            spot = None
            for ref in refs:
                c, half = _surface_world(ref, body_pose)
                if ref.kind == "in" and model.size_m[2] > ref.clearance_m + 1e-6:
                    continue
                prefer = c[:2] if o.at is None else c[:2] + _rot(body_pose[ref.body][1]) @ np.array(o.at)
                xy = _free_spot(c[:2], half, obj_half, taken.get((o.receptacle, ref.name), []), prefer)
                if xy is not None:
                    spot = (ref, c, xy)
                    break
            if spot is None:
                raise SceneError(f"{field_}.{key}: no free spot {key} '{o.receptacle}' for a {o.category}")
            ref, c, (x, y) = spot
            z = rest_height(float(c[2]), rec.category, o.category, model.size_m[2])
            taken.setdefault((o.receptacle, ref.name), []).append(
                Rect(x - obj_half[0], y - obj_half[1], x + obj_half[0], y + obj_half[1]))
            added = attach_asset(root, model, o.id, (x, y, z), yaw, free=True)
            register(o.id, model, added, (x, y, z), yaw)
            parents[o.id] = o.receptacle
            parent_surface[o.id] = ref.name
            entries.append(CatalogEntry(o.id, CATEGORIES[o.category], added.body, room=room_at(spec, x, y),
                                        size_m=model.size_m))
            done.add(o.id)
    return parents, parent_surface


def _fill_catalog(model, entries, models, added_all, surfaces, users) -> None:
    for e in entries:
        a = added_all.get(e.id)
        if a is None:  # structure, agents and user assets: every geom of the body and of the bodies under it
            bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, e.body)
            e.geoms = [g for g in range(model.ngeom) if model.body_rootid[model.geom_bodyid[g]] == bid]
        else:
            e.geoms = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, n) for n in a.geoms]
            opens = {lk.name: lk.joint.open for lk in models[e.id].links if lk.joint is not None}
            e.joints = [(jname, opens[link], f"{e.id}/{link}") for link, jname in a.joints.items()]
        if e.id in users:
            e.joints = list(users[e.id].joints)
        e.surfaces = surfaces.get(e.id, [])


def _default_lights(spec: SceneSpec):
    from .spec import LightSpec

    return [LightSpec(pos=((r.min[0] + r.max[0]) / 2, (r.min[1] + r.max[1]) / 2, spec.wall_height_m - 0.1))
            for r in spec.rooms]


def _inside(fp: Rect, room: Rect, margin: float) -> bool:
    return (fp.xmin >= room.xmin + margin - 1e-6 and fp.ymin >= room.ymin + margin - 1e-6
            and fp.xmax <= room.xmax - margin + 1e-6 and fp.ymax <= room.ymax - margin + 1e-6)


def _fmt(r: Rect) -> str:
    return f"[{r.xmin:.2f}, {r.ymin:.2f}]-[{r.xmax:.2f}, {r.ymax:.2f}]"


def _grid(spec: SceneSpec, footprints: dict[str, Rect], door_axes: list[str]) -> OccupancyGrid:
    rooms = [Rect(r.min[0], r.min[1], r.max[0], r.max[1]) for r in spec.rooms]
    openings = []
    for d, axis in zip(spec.doors, door_axes, strict=True):
        horizontal = axis == "x"
        w, t = d.width_m / 2 - AGENT_RADIUS_M, 0.5  # the agent clears the door frame
        openings.append(Rect(d.at[0] - w, d.at[1] - t, d.at[0] + w, d.at[1] + t) if horizontal
                        else Rect(d.at[0] - t, d.at[1] - w, d.at[0] + t, d.at[1] + w))
    return OccupancyGrid.from_footprints(rooms, list(footprints.values()), agent_radius_m=AGENT_RADIUS_M,
                                         openings=openings)


def _check_reachability(scene: Scene) -> None:
    spec, grid = scene.spec, scene.grid
    src = spec.source
    starts = {}
    for field_, (x, y, h) in (("ego_spawn", spec.ego_spawn), ("human_spawn", spec.human_spawn)):
        if int(h) % 90 or abs(h - int(h)) > 0:
            raise SceneError(f"{src}: {field_}: heading {h} must be a multiple of 90")
        i, j = grid.cell_of(x, y)
        cx, cy = grid.center(i, j)
        if not grid.in_bounds(i, j) or abs(cx - x) > 1e-6 or abs(cy - y) > 1e-6:
            raise SceneError(f"{src}: {field_}: ({x}, {y}) is not a {grid.step_m} m grid point")
        if not grid.is_free(i, j):
            raise SceneError(f"{src}: {field_}: ({x}, {y}) is blocked by furniture or a wall")
        starts[field_] = (i, j)
    reach = grid.reachable(starts["ego_spawn"])
    if starts["human_spawn"] not in reach:
        raise SceneError(f"{src}: human_spawn: not reachable from ego_spawn")
    pts = np.array([grid.center(i, j) for i, j in sorted(reach)])
    for kind, items in (("furniture", spec.furniture), ("objects", spec.objects)):
        for i, it in enumerate(items):
            e = scene.catalog[it.id]
            bid = mujoco.mj_name2id(scene.model, mujoco.mjtObj.mjOBJ_BODY, e.body)
            xy = scene.model.body_pos[bid][:2] if kind == "objects" else np.array(it.pos)
            if e.role == "structure":
                continue
            half = 0.0 if kind == "objects" else min(e.size_m[:2]) / 2
            if np.min(np.hypot(*(pts - xy).T)) > INTERACT_M + half - 0.05:
                raise SceneError(f"{src}: {kind}[{i}] ({it.id}): no reachable grid point within "
                                 f"{INTERACT_M} m (blocked in by furniture or walls)")


# Scenes this process built, as compressed pickles (a fresh copy per call: nothing is shared), least recently used
# first. Composing a scene through dm_control costs 0.2-3 s (an 8-room house the most); a copy costs 0.02-0.2 s.
# The whole bytes kept stay under MEMO_BYTES (a house is about 13 MB, a room 2.5 MB); the test session raises it.
MEMO_BYTES = 64 << 20
_MEMO: OrderedDict[tuple[str, str], bytes] = OrderedDict()


def load_scene(name_or_path: str, *, keep_mjcf: bool = False) -> Scene:
    """Load, validate and compile a scene by name (``kitchen_1``) or path. A scene this process built before from
    the same file and content comes back as a copy of that build (:data:`MEMO_BYTES`), except one with user
    assets (their files are not part of the key) or one asked for with its MJCF tree."""
    path = resolve_scene(name_or_path)
    spec = load_scene_file(path)
    if keep_mjcf or MEMO_BYTES <= 0 or any(f.asset is not None for f in spec.furniture):
        return build_scene(spec, keep_mjcf=keep_mjcf)
    key = (str(Path(path).resolve()), spec.model_dump_json())
    blob = _MEMO.get(key)
    if blob is not None:
        _MEMO.move_to_end(key)
        return pickle.loads(zlib.decompress(blob))
    scene = build_scene(spec)
    blob = zlib.compress(pickle.dumps(scene, protocol=pickle.HIGHEST_PROTOCOL), 1)
    if len(blob) <= MEMO_BYTES:
        _MEMO[key] = blob
        while sum(map(len, _MEMO.values())) > MEMO_BYTES:
            _MEMO.popitem(last=False)
    return scene


def openable_problems(scene: Scene, min_depth_m: float = 0.01) -> list[str]:
    """What keeps an openable carrier from working, found by opening each in turn (``hitmem validate`` prints these
    as warnings, ``--strict`` makes them errors): a door, drawer or lid that, open, cuts more than ``min_depth_m``
    into a wall or other furniture (MuJoCo's collision pass over the opened pose), and an inside surface with no
    reachable grid point within the 1.5 m reach once open."""
    from .world import World

    w = World(scene)
    cat, grid = scene.catalog, scene.grid
    reach = grid.reachable(grid.cell_of(*scene.spec.ego_spawn[:2]))
    pts = np.array([grid.center(i, j) for i, j in sorted(reach)])
    out = []
    for e in cat.entries.values():
        if e.role != "carrier" or not w.is_openable(e.id):
            continue
        w.set_open(e.id, True)
        mujoco.mj_collision(w.model, w.data)
        hits: dict[str, float] = {}
        for c in w.data.contact[:w.data.ncon]:
            a, b = cat.object_of_geom(c.geom1), cat.object_of_geom(c.geom2)
            other = b if a == e.id else a if b == e.id else None
            if other is not None and other != e.id and -c.dist > min_depth_m:
                hits[other] = max(hits.get(other, 0.0), -float(c.dist))
        for other, depth in sorted(hits.items()):
            out.append(f"{e.id}: open, it cuts {100 * depth:.0f} cm into {other}")
        for ref in e.surfaces:
            centre = w.surface_world(ref)[0]
            if len(pts) and np.min(np.hypot(*(pts - centre[:2]).T)) > INTERACT_M:
                out.append(f"{e.id}: its inside ({ref.name}) is out of reach of every reachable grid point")
        w.set_open(e.id, False)
    return out


__all__ = ["Catalog", "CatalogEntry", "Scene", "SurfaceRef", "build_scene", "load_scene", "openable_problems",
           "EGO_CAMERA"]
