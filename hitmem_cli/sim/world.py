"""The physical state of a scene: agents, held objects, open/closed, placement, settling, ground-truth queries.

``World`` owns a ``mujoco.MjData``. Agents are mocap bodies moved on the navigation grid; carried objects are free
bodies. The world keeps the containment tree (which receptacle and surface each object is on or in, who holds
what) and moves contents rigidly with whatever carries them: a held object rides with its agent, a drawer's
contents slide with the drawer, an apple rides in the bowl that is picked up. Physics runs only to settle a
placement; agents, held objects and joints are pinned meanwhile, and an object that physics knocks off its
receptacle is put back on its computed resting pose (so the tree and the geometry always agree).

This module applies changes; the rules (visibility, reach, compatibility) are checked in ``actions.py``.
Queries here are ground truth, for the simulator, the external agent, the expert and the metrics only.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import mujoco
import numpy as np

from .scene import (
    EGO_CAMERA,
    HANGING,
    Scene,
    SurfaceRef,
    _free_spot,
    footprint,
    half_extents,
    rest_height,
    room_at,
)

AGENTS = ("ego", "human")
HORIZON_LIMITS_DEG = (-30.0, 60.0)
_HOLD_OFFSET = {"ego": (0.45, 0.0, 0.95), "human": (0.35, -0.22, 0.9)}
SETTLE_STEPS = 150
PUT_HEIGHT_M = 1.0


@dataclass
class AgentState:
    """Grid cell (i, j), heading in degrees (0 = +x, counter-clockwise) and camera horizon (+ looks down)."""

    cell: tuple[int, int]
    heading: int
    horizon: float = 0.0
    held: str | None = None


def _yaw_of(xmat: np.ndarray) -> float:
    m = xmat.reshape(3, 3)
    return float(np.degrees(np.arctan2(m[1, 0], m[0, 0])))


def _quat_yaw(deg: float) -> np.ndarray:
    h = np.radians(deg) / 2
    return np.array([np.cos(h), 0.0, 0.0, np.sin(h)])


class World:
    """Mutable simulation state of one scene."""

    def __init__(self, scene: Scene):
        # a private copy: the world edits the model (camera tilt, collisions of held objects), and several
        # worlds may share one compiled scene
        self.scene, self.model, self.catalog = scene, copy.deepcopy(scene.model), scene.catalog
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._body = {e.id: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, e.body)
                      for e in self.catalog.entries.values()}
        self._mocap = {a: int(m.body_mocapid[self._body[a]]) for a in AGENTS}
        self._free_adr = {}
        for e in self.catalog.of_role("carried"):
            jid = int(m.body_jntadr[self._body[e.id]])  # its base body's free joint (``sim.mjcf``)
            self._free_adr[e.id] = (int(m.jnt_qposadr[jid]), int(m.jnt_dofadr[jid]))
        # per openable, each door / drawer / lid: (qpos address, dof address, open value, link body id)
        self._joints: dict[str, list[tuple[int, int, float, int]]] = {}
        for e in self.catalog.entries.values():
            for jname, open_value, link_body in e.joints:
                jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, jname)
                bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, link_body)
                self._joints.setdefault(e.id, []).append(
                    (int(m.jnt_qposadr[jid]), int(m.jnt_dofadr[jid]), open_value, bid))
        self._geom_contype = m.geom_contype.copy()
        self._geom_conaff = m.geom_conaffinity.copy()
        self._cam_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, EGO_CAMERA)
        self._cam_quat0 = m.cam_quat[self._cam_id].copy()
        self.reset()

    # ---- lifecycle -------------------------------------------------------------------------------------------

    def reset(self) -> None:
        """Back to the scene's initial state: objects on their declared receptacles, everything closed."""
        mujoco.mj_resetData(self.model, self.data)
        self.model.geom_contype[:] = self._geom_contype
        self.model.geom_conaffinity[:] = self._geom_conaff
        self.parent = dict(self.scene.parents)
        self.parent_surface = dict(self.scene.parent_surface)
        self.holder: dict[str, str] = {}
        self._carry_rel: dict[str, dict] = {}
        self.is_open_state = {oid: False for oid in self._joints}
        self.agents: dict[str, AgentState] = {}
        spec = self.scene.spec
        for a, (x, y, h) in (("ego", spec.ego_spawn), ("human", spec.human_spawn)):
            self.set_agent(a, self.scene.grid.cell_of(x, y), int(h) % 360)
        self.set_horizon(0.0)
        self._rest = {oid: self.data.qpos[adr:adr + 7].copy() for oid, (adr, _) in self._free_adr.items()}
        self.settle(list(self._free_adr))

    # ---- ground truth queries ----------------------------------------------------------------------------------

    def body_pose(self, body_id: int) -> tuple[np.ndarray, np.ndarray]:
        return self.data.xpos[body_id].copy(), self.data.xmat[body_id].reshape(3, 3).copy()

    def position(self, obj_id: str) -> np.ndarray:
        """World position of an object's origin (bottom centre for carried objects), metres."""
        return self.data.xpos[self._body[obj_id]].copy()

    def is_open(self, obj_id: str) -> bool:
        return self.is_open_state.get(obj_id, False)

    def held_by(self, agent: str) -> str | None:
        return self.agents[agent].held

    def contents(self, obj_id: str) -> list[str]:
        """Objects on or in ``obj_id``, transitively (an apple in a bowl in a fridge counts for the fridge)."""
        out, stack = [], [obj_id]
        while stack:
            cur = stack.pop()
            kids = sorted(o for o, p in self.parent.items() if p == cur)
            out += kids
            stack += kids
        return out

    def enclosing_closed(self, obj_id: str) -> str | None:
        """The nearest closed openable that ``obj_id`` is inside (directly or through its receptacles), if any."""
        cur = obj_id
        while cur in self.parent:
            cur = self.parent[cur]
            if self.catalog[cur].info.openable and not self.is_open(cur):
                return cur
        return None

    def surface_world(self, ref: SurfaceRef) -> tuple[np.ndarray, tuple[float, float], float]:
        """World centre, axis-aligned half extents and yaw (deg) of a surface at the current state."""
        bid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, ref.body)
        pos, rot = self.body_pose(bid)
        c = pos + rot @ np.array(ref.center)
        yaw = _yaw_of(rot)
        return c, half_extents(*ref.half_extent_m, yaw), yaw

    def support_of(self, obj_id: str) -> tuple[str, str] | None:
        """(receptacle id, surface name) that ``obj_id`` physically rests on or in, from the geometry."""
        if obj_id in self.holder:
            return None
        p = self.position(obj_id)
        own = {obj_id, *self.contents(obj_id)}
        best, best_dz = None, 0.04
        for e in self.catalog.entries.values():
            if e.id in own or not e.surfaces:
                continue
            for ref in e.surfaces:
                c, (hx, hy), _ = self.surface_world(ref)
                if abs(p[0] - c[0]) > hx + 0.05 or abs(p[1] - c[1]) > hy + 0.05:
                    continue
                z = p[2]
                if (e.category, self.catalog[obj_id].category) in HANGING:
                    z += self.catalog[obj_id].size_m[2]
                dz = abs(z - c[2])
                if dz < best_dz:
                    best, best_dz = (e.id, ref.name), dz
        return best

    def room_of(self, obj_id: str) -> str:
        """The room an object is in now (by its position)."""
        x, y, _ = self.position(obj_id)
        return room_at(self.scene.spec, x, y)

    def agent_xy(self, agent: str) -> np.ndarray:
        return np.array(self.scene.grid.center(*self.agents[agent].cell))

    # ---- changes ---------------------------------------------------------------------------------------------

    def set_agent(self, agent: str, cell: tuple[int, int], heading: int) -> None:
        """Teleport an agent to a grid cell and heading; what it holds rides along."""
        x, y = self.scene.grid.center(*cell)
        mid = self._mocap[agent]
        state = self.agents.get(agent)
        horizon = state.horizon if state else 0.0
        held = state.held if state else None
        self.agents[agent] = AgentState(tuple(cell), int(heading) % 360, horizon, held)
        self.data.mocap_pos[mid] = [x, y, 0.0]
        self.data.mocap_quat[mid] = _quat_yaw(heading)
        if held is not None:
            self._carry(agent)
        self.forward()

    def set_horizon(self, deg: float) -> None:
        """Tilt the ego camera: positive looks down; clamped to the AI2-THOR range [-30, 60] degrees."""
        deg = float(np.clip(deg, *HORIZON_LIMITS_DEG))
        self.agents["ego"].horizon = deg
        h = np.radians(deg) / 2
        pitch = np.array([np.cos(h), 0.0, np.sin(h), 0.0])  # about the body y axis: +x tilts towards -z
        out = np.empty(4)
        mujoco.mju_mulQuat(out, pitch, self._cam_quat0)
        self.model.cam_quat[self._cam_id] = out
        self.forward()

    def forward(self) -> None:
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)

    def is_openable(self, obj_id: str) -> bool:
        return obj_id in self._joints

    def set_open(self, obj_id: str, is_open: bool) -> None:
        """Open or close all doors / drawers / lids of an openable; contents on a moving link move with it."""
        rel = {bid: self._relative_poses(self._riders_of_link(obj_id, bid), bid)
               for _, _, _, bid in self._joints[obj_id]}
        for adr, dof, open_value, _ in self._joints[obj_id]:
            self.data.qpos[adr] = open_value if is_open else 0.0
            self.data.qvel[dof] = 0.0
        self.is_open_state[obj_id] = is_open
        self.forward()
        for bid, r in rel.items():
            self._apply_relative(r, bid)
        self.forward()

    def pick(self, agent: str, obj_id: str) -> None:
        """``agent`` takes ``obj_id`` (with its contents) in hand."""
        self.agents[agent].held = obj_id
        self.holder[obj_id] = agent
        self.parent.pop(obj_id, None)
        self.parent_surface.pop(obj_id, None)
        for o in (obj_id, *self.contents(obj_id)):
            self._set_collision(o, False)
        self._carry_rel[agent] = self._relative_poses(self.contents(obj_id), self._body[obj_id])
        self._carry(agent)
        self.forward()

    def free_spot(self, obj_id: str, receptacle: str) -> tuple[SurfaceRef, np.ndarray] | None:
        """Where ``obj_id`` would go on/in ``receptacle``: the first surface with room, and the base position."""
        size = self.catalog[obj_id].size_m
        # an agent puts things where it can: the surface nearest its hand height first, not the lowest shelf
        placed = [(ref, *self.surface_world(ref)) for ref in self.catalog[receptacle].surfaces]
        for ref, c, half, yaw in sorted(placed, key=lambda s: abs(s[1][2] - PUT_HEIGHT_M)):
            if ref.kind == "in" and size[2] > ref.clearance_m + 1e-6:
                continue
            taken = list(self.scene.fixtures.get((receptacle, ref.name), []))
            for o, s in self.parent_surface.items():
                if self.parent.get(o) == receptacle and s == ref.name and o != obj_id:
                    o_yaw = _yaw_of(self.data.xmat[self._body[o]])
                    taken.append(footprint(self.position(o), self.catalog[o].size_m, o_yaw))
            xy = _free_spot(c[:2], half, half_extents(size[0] / 2, size[1] / 2, yaw), taken, c[:2])
            if xy is not None:
                z = rest_height(c[2], self.catalog[receptacle].category, self.catalog[obj_id].category, size[2])
                return ref, np.array([xy[0], xy[1], z])
        return None

    def place(self, agent: str, receptacle: str) -> bool:
        """Put what ``agent`` holds on/in ``receptacle`` at a free spot and let it settle. False if no room."""
        obj_id = self.agents[agent].held
        spot = self.free_spot(obj_id, receptacle)
        if spot is None:
            return False
        ref, pos = spot
        _, _, yaw = self.surface_world(ref)
        rel = self._carry_rel.pop(agent, {})
        self._set_pose(obj_id, pos, _quat_yaw(yaw))
        self.forward()
        self._apply_relative(rel, self._body[obj_id])
        self.agents[agent].held = None
        del self.holder[obj_id]
        self.parent[obj_id] = receptacle
        self.parent_surface[obj_id] = ref.name
        moved = [obj_id, *self.contents(obj_id)]
        for o in moved:
            self._set_collision(o, True)
        self.forward()
        self._rest.update({o: self.data.qpos[self._free_adr[o][0]:self._free_adr[o][0] + 7].copy() for o in moved})
        self.settle(moved)
        return True

    def settle(self, objects: list[str]) -> None:
        """Step physics so ``objects`` come to rest; anything knocked off its receptacle goes back to rest pose."""
        pinned = [o for o in self._free_adr if o not in objects]
        saved = {o: self.data.qpos[self._free_adr[o][0]:self._free_adr[o][0] + 7].copy() for o in pinned}
        joints = [(adr, dof, float(self.data.qpos[adr])) for js in self._joints.values() for adr, dof, _, _ in js]
        for _ in range(SETTLE_STEPS):
            mujoco.mj_step(self.model, self.data)
            for o, q in saved.items():
                adr, dof = self._free_adr[o]
                self.data.qpos[adr:adr + 7] = q
                self.data.qvel[dof:dof + 6] = 0.0
            for adr, dof, v in joints:
                self.data.qpos[adr] = v
                self.data.qvel[dof] = 0.0
        self.data.qvel[:] = 0.0
        self.forward()
        for o in objects:
            if o in self.holder:
                continue
            want = (self.parent.get(o), self.parent_surface.get(o))
            if self.support_of(o) != want or self._tilt_deg(o) > 20.0:
                adr, _ = self._free_adr[o]
                self.data.qpos[adr:adr + 7] = self._rest[o]
        self.forward()

    # ---- internals -------------------------------------------------------------------------------------------

    def _tilt_deg(self, obj_id: str) -> float:
        z = self.data.xmat[self._body[obj_id]].reshape(3, 3)[:, 2]
        return float(np.degrees(np.arccos(np.clip(z[2], -1, 1))))

    def _set_pose(self, obj_id: str, pos, quat) -> None:
        adr, dof = self._free_adr[obj_id]
        self.data.qpos[adr:adr + 3] = pos
        self.data.qpos[adr + 3:adr + 7] = quat
        self.data.qvel[dof:dof + 6] = 0.0

    def _set_collision(self, obj_id: str, on: bool) -> None:
        for g in self.catalog[obj_id].geoms:
            self.model.geom_contype[g] = self._geom_contype[g] if on else 0
            self.model.geom_conaffinity[g] = self._geom_conaff[g] if on else 0

    def _riders_of_link(self, obj_id: str, link_body: int) -> list[str]:
        """Objects resting on surfaces of one moving link of an openable (a drawer's contents), with theirs."""
        name = mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_BODY, link_body)
        link_surfaces = {s.name for s in self.catalog[obj_id].surfaces if s.body == name}
        direct = [o for o, p in self.parent.items() if p == obj_id and self.parent_surface.get(o) in link_surfaces]
        out = []
        for o in direct:
            out += [o, *self.contents(o)]
        return out

    def _relative_poses(self, objs: list[str], ref_body: int) -> dict[str, tuple]:
        """Poses of ``objs`` in the frame of MuJoCo body ``ref_body``."""
        p0, r0 = self.body_pose(ref_body)
        out = {}
        for o in objs:
            p, r = self.body_pose(self._body[o])
            out[o] = (r0.T @ (p - p0), r0.T @ r)
        return out

    def _apply_relative(self, rel: dict[str, tuple], ref_body: int) -> None:
        p0, r0 = self.body_pose(ref_body)
        for o, (dp, dr) in rel.items():
            q = np.empty(4)
            mujoco.mju_mat2Quat(q, (r0 @ dr).ravel())
            self._set_pose(o, p0 + r0 @ dp, q)

    def _carry(self, agent: str) -> None:
        """Put the held object (and its contents) at the agent's hand."""
        obj_id = self.agents[agent].held
        st = self.agents[agent]
        x, y = self.scene.grid.center(*st.cell)
        a = np.radians(st.heading)
        fx, fy, fz = _HOLD_OFFSET[agent]
        pos = [x + fx * np.cos(a) - fy * np.sin(a), y + fx * np.sin(a) + fy * np.cos(a), fz]
        self._set_pose(obj_id, pos, _quat_yaw(st.heading))
        self.forward()
        self._apply_relative(self._carry_rel.get(agent, {}), self._body[obj_id])
