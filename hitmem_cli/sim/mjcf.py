"""Asset models -> MJCF models composed with ``dm_control.mjcf`` (PyMJCF), the MuJoCo ecosystem's convention.

Each asset is its own ``mjcf.RootElement`` (model name: the object's id), attached into the scene's root model at
its pose; the attachment frame is the asset's base body, and every name inside the asset is scoped by its id
(``<id>/<name>``). Names: base body ``<id>/`` (the attachment frame), link bodies ``<id>/<link>``, geoms
``<id>/<link>_v<k>`` (visual) and ``<id>/<link>_c<k>`` (collision), joints ``<id>/<link>`` (a door, drawer or lid)
and a carried object's free joint on its base body.

Visual parts of one link that share a colour become one mesh geom in group 0 (contype 0); collision parts become
primitive geoms in group 3, which the default render options hide. Inertia comes from group 3 only
(``compiler.inertiagrouprange``), so visual meshes add no mass. Meshes are binary ``.msh`` assets
(:func:`msh_bytes`), which ``hitmem scenes export`` writes beside the model's XML.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
import trimesh
from dm_control import mjcf

from .assets import AssetModel, Part

VISUAL_GROUP = 0
COLLISION_GROUP = 3


@dataclass
class AddedAsset:
    """Names of what :func:`attach_asset` created, for the catalog."""

    body: str
    geoms: list[str] = field(default_factory=list)
    joints: dict[str, str] = field(default_factory=dict)  # link name -> joint name


def yaw_quat(yaw_deg: float) -> list[float]:
    h = np.radians(yaw_deg) / 2
    return [float(np.cos(h)), 0.0, 0.0, float(np.sin(h))]


def new_root(model_name: str, *, width: int = 400, height: int = 400) -> mjcf.RootElement:
    """An empty scene model with the simulator's compile and render defaults (no shadows, no MSAA)."""
    root = mjcf.RootElement(model=model_name)
    root.compiler.inertiagrouprange = [COLLISION_GROUP, COLLISION_GROUP]
    root.compiler.angle = "radian"
    root.option.timestep = 0.004
    glob = root.visual.get_children("global")
    glob.offwidth, glob.offheight = width, height
    root.visual.quality.offsamples = 0
    root.visual.quality.shadowsize = 0
    root.visual.headlight.ambient = [0.5, 0.5, 0.5]
    root.visual.headlight.diffuse = [0.35, 0.35, 0.35]
    root.visual.map.znear = 0.01
    root.statistic.extent = 10.0
    return root


def compile_root(root: mjcf.RootElement) -> mujoco.MjModel:
    """The composed model compiled by MuJoCo from its XML and assets."""
    return mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())


def msh_bytes(mesh: trimesh.Trimesh) -> bytes:
    """``mesh`` in MuJoCo's binary ``.msh`` format: the vertex, normal, texcoord and face counts (int32), then the
    float32 vertices and the int32 faces. MuJoCo keeps mesh vertices as float32 (``mjsMesh.uservert``), so this is
    the model an inline ``vertex`` list would give, and it is written and read without formatting numbers."""
    v = np.ascontiguousarray(mesh.vertices, dtype="<f4")
    f = np.ascontiguousarray(mesh.faces, dtype="<i4")
    return np.array([len(v), 0, 0, len(f)], dtype="<i4").tobytes() + v.tobytes() + f.tobytes()


def add_mesh(root: mjcf.RootElement, name: str, mesh: trimesh.Trimesh):
    """A mesh asset of ``root`` from ``mesh`` (``.msh`` contents, named by their hash when the model is written)."""
    return root.asset.add("mesh", name=name, file=mjcf.Asset(msh_bytes(mesh), ".msh"))


def _add_primitive(root, body, name: str, part: Part) -> None:
    kw = dict(name=name, type=part.shape, pos=list(part.pos), quat=part.quat(), rgba=list(part.rgba),
              group=COLLISION_GROUP, contype=1, conaffinity=1, friction=[1.0, 0.01, 0.001])
    if part.shape == "mesh":
        kw["mesh"] = add_mesh(root, name, part.mesh)
        kw["pos"], kw["quat"] = [0, 0, 0], [1, 0, 0, 0]
    else:
        kw["size"] = list(part.size) + [0.0] * (3 - len(part.size))
    body.add("geom", **kw)


def _add_link_geoms(root, body, link: str, parts: list[Part], names: list[str]) -> None:
    by_colour: dict[tuple, list[trimesh.Trimesh]] = {}
    for p in parts:
        if p.visual:
            by_colour.setdefault(tuple(round(c, 4) for c in p.rgba), []).append(p.to_trimesh())
    for k, (rgba, meshes) in enumerate(by_colour.items()):
        name = f"{link}_v{k}"
        mesh = trimesh.util.concatenate(meshes) if len(meshes) > 1 else meshes[0]
        body.add("geom", name=name, type="mesh", mesh=add_mesh(root, name, mesh), rgba=list(rgba),
                 group=VISUAL_GROUP, contype=0, conaffinity=0, density=0)
        names.append(name)
    for k, p in enumerate(q for q in parts if q.collide):
        name = f"{link}_c{k}"
        _add_primitive(root, body, name, p)
        names.append(name)


def asset_root(model: AssetModel, obj_id: str) -> tuple[mjcf.RootElement, AddedAsset]:
    """``model`` as its own MJCF model named ``obj_id``, in the asset's frame, and the scoped names it will have
    once attached. Links with a joint become child bodies with a limited hinge or slide joint."""
    root = mjcf.RootElement(model=obj_id)
    names: list[str] = []
    joints: dict[str, str] = {}
    _add_link_geoms(root, root.worldbody, model.base.name, model.base.parts, names)
    for link in model.links[1:]:
        child = root.worldbody.add("body", name=link.name, pos=list(link.pos))
        if link.joint is not None:
            j = link.joint
            child.add("joint", name=link.name, type=j.kind, axis=list(j.axis), pos=list(j.pos),
                      range=list(j.range), limited=True, damping=5.0, armature=0.1)
            joints[link.name] = f"{obj_id}/{link.name}"
        _add_link_geoms(root, child, link.name, link.parts, names)
        if not any(p.collide for p in link.parts):
            # a jointed body needs mass; give it a tiny invisible collision-free inertial
            child.add("geom", name=f"{link.name}_inertia", type="sphere", size=[0.01, 0, 0], group=COLLISION_GROUP,
                      contype=0, conaffinity=0)
            names.append(f"{link.name}_inertia")
    return root, AddedAsset(body=f"{obj_id}/", geoms=[f"{obj_id}/{n}" for n in names], joints=joints)


def attach(parent: mjcf.RootElement, child: mjcf.RootElement, pos, yaw_deg: float = 0.0, *, free: bool = False):
    """Attach ``child`` into ``parent``'s world at ``pos`` (metres) turned by ``yaw_deg``; ``free`` gives the
    attachment frame (the child's base body) a free joint (carried objects); furniture stays fixed. Returns the
    frame."""
    frame = parent.attach(child)
    frame.pos, frame.quat = list(pos), yaw_quat(yaw_deg)
    if free:
        frame.add("freejoint")
    return frame


def attach_asset(root: mjcf.RootElement, model: AssetModel, obj_id: str, pos, yaw_deg: float = 0.0,
                 *, free: bool = False) -> AddedAsset:
    """Add ``model`` as object ``obj_id`` to the scene model ``root`` (:func:`asset_root`, :func:`attach`)."""
    child, added = asset_root(model, obj_id)
    attach(root, child, pos, yaw_deg, free=free)
    return added
