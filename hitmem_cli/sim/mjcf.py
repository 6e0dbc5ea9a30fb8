"""Asset models -> MuJoCo bodies through ``mujoco.MjSpec``.

Visual parts of one link that share a colour become one mesh geom in group 0 (contype 0); collision parts become
primitive geoms in group 3, which the default render options hide. Inertia comes from group 3 only
(``compiler.inertiagrouprange``), so visual meshes add no mass. Names: base body ``<id>``, link bodies
``<id>/<link>``, geoms ``<id>/<link>/v<k>`` (visual) and ``<id>/<link>/c<k>`` (collision), joints
``<id>/<link>/joint``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
import trimesh

from .assets import AssetModel, Part

VISUAL_GROUP = 0
COLLISION_GROUP = 3

_GEOM_TYPES = {
    "box": mujoco.mjtGeom.mjGEOM_BOX,
    "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
    "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
    "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE,
    "ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID,
    "mesh": mujoco.mjtGeom.mjGEOM_MESH,
}


@dataclass
class AddedAsset:
    """Names of what :func:`add_asset` created, for the catalog."""

    body: str
    geoms: list[str] = field(default_factory=list)
    joints: dict[str, str] = field(default_factory=dict)  # link name -> joint name


def yaw_quat(yaw_deg: float) -> list[float]:
    h = np.radians(yaw_deg) / 2
    return [float(np.cos(h)), 0.0, 0.0, float(np.sin(h))]


def new_spec(model_name: str, *, width: int = 400, height: int = 400) -> mujoco.MjSpec:
    """An empty spec with the simulator's compile and render defaults (no shadows, no MSAA)."""
    spec = mujoco.MjSpec()
    spec.modelname = model_name
    spec.compiler.inertiagrouprange = [COLLISION_GROUP, COLLISION_GROUP]
    spec.compiler.degree = False
    spec.option.timestep = 0.004
    spec.visual.global_.offwidth = width
    spec.visual.global_.offheight = height
    spec.visual.quality.offsamples = 0
    spec.visual.quality.shadowsize = 0
    spec.visual.headlight.ambient = [0.5, 0.5, 0.5]
    spec.visual.headlight.diffuse = [0.35, 0.35, 0.35]
    spec.visual.map.znear = 0.01
    spec.stat.extent = 10.0
    return spec


def add_mesh(spec: mujoco.MjSpec, name: str, mesh: trimesh.Trimesh) -> str:
    m = spec.add_mesh(name=name)
    m.uservert = np.asarray(mesh.vertices, dtype=np.float64).ravel().tolist()
    m.userface = np.asarray(mesh.faces, dtype=np.int64).ravel().tolist()
    return name


def _add_primitive(body, name: str, part: Part, spec: mujoco.MjSpec):
    kw = dict(name=name, type=_GEOM_TYPES[part.shape], pos=list(part.pos), quat=part.quat(), rgba=list(part.rgba),
              group=COLLISION_GROUP, contype=1, conaffinity=1, friction=[1.0, 0.01, 0.001])
    if part.shape == "mesh":
        kw["meshname"] = add_mesh(spec, name, part.mesh)
        kw["pos"], kw["quat"] = [0, 0, 0], [1, 0, 0, 0]
    else:
        size = list(part.size) + [0.0] * (3 - len(part.size))
        kw["size"] = size
    body.add_geom(**kw)


def _add_link_geoms(spec, body, prefix: str, parts: list[Part], out: AddedAsset) -> None:
    by_colour: dict[tuple, list[trimesh.Trimesh]] = {}
    for p in parts:
        if p.visual:
            by_colour.setdefault(tuple(round(c, 4) for c in p.rgba), []).append(p.to_trimesh())
    for k, (rgba, meshes) in enumerate(by_colour.items()):
        name = f"{prefix}/v{k}"
        mesh = trimesh.util.concatenate(meshes) if len(meshes) > 1 else meshes[0]
        add_mesh(spec, name, mesh)
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=list(rgba),
                      group=VISUAL_GROUP, contype=0, conaffinity=0, density=0)
        out.geoms.append(name)
    for k, p in enumerate(q for q in parts if q.collide):
        name = f"{prefix}/c{k}"
        _add_primitive(body, name, p, spec)
        out.geoms.append(name)


def add_asset(spec: mujoco.MjSpec, parent, model: AssetModel, obj_id: str, pos, yaw_deg: float = 0.0,
              *, free: bool = False) -> AddedAsset:
    """Add ``model`` as body ``obj_id`` under ``parent`` at ``pos`` (metres, parent frame) turned by ``yaw_deg``.

    ``free`` gives the base a free joint (carried objects); furniture stays fixed. Links with a joint become child
    bodies with a limited hinge or slide joint.
    """
    body = parent.add_body(name=obj_id, pos=list(pos), quat=yaw_quat(yaw_deg))
    out = AddedAsset(body=obj_id)
    if free:
        body.add_freejoint(name=f"{obj_id}/free")
    _add_link_geoms(spec, body, f"{obj_id}/{model.base.name}", model.base.parts, out)
    for link in model.links[1:]:
        child = body.add_body(name=f"{obj_id}/{link.name}", pos=list(link.pos))
        if link.joint is not None:
            j = link.joint
            jname = f"{obj_id}/{link.name}/joint"
            child.add_joint(name=jname,
                            type=mujoco.mjtJoint.mjJNT_HINGE if j.kind == "hinge" else mujoco.mjtJoint.mjJNT_SLIDE,
                            axis=list(j.axis), pos=list(j.pos), range=list(j.range),
                            limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                            damping=5.0, armature=0.1)
            out.joints[link.name] = jname
        _add_link_geoms(spec, child, f"{obj_id}/{link.name}", link.parts, out)
        if not any(p.collide for p in link.parts):
            # a jointed body needs mass; give it a tiny invisible collision-free inertial
            child.add_geom(name=f"{obj_id}/{link.name}/inertia", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.01, 0, 0],
                           group=COLLISION_GROUP, contype=0, conaffinity=0)
            out.geoms.append(f"{obj_id}/{link.name}/inertia")
    return out
