"""The Dyna-THOR action space and its AI2-THOR-like rules.

Low-level actions cost one step each: MoveAhead (0.25 m), RotateLeft / RotateRight (90 deg), LookUp / LookDown
(30 deg, horizon clamped to [-30, 60]), PickupObject, PutObject, OpenObject, CloseObject, Done. GoToPosition
(and, for the external agent and the expert only, GoToObject) expand into the A* sequence of low-level steps.

The ego names the object it acts on by a world point or a pixel of its last frame, never by a simulator id; the
simulator resolves what is there. Rules: the target is visible (it has pixels in the ego's current frame) and
within 1.5 m of the agent's vertical axis; PickupObject needs a pickupable target, an empty hand and no closed
receptacle around the target; PutObject needs a held object and a compatible receptacle that is open; a movable
receptacle carries its contents. A failed action returns its reason and still costs a step.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..vocabulary import can_place
from .world import World

MOVE_STEP_M = 0.25
LOOK_STEP_DEG = 30.0
INTERACT_M = 1.5
# GoToObject stops within this horizontal distance of the target, inside the 1.5 m reach; the ego prefers cells
# from which its camera sees the target (from too close, a 1.5 m camera cannot see into low compartments)
GOTO_OBJECT_M = 1.4
MIN_VISIBLE_PX = 1

LOW_LEVEL = ("MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown")
OBJECT_ACTIONS = ("PickupObject", "PutObject", "OpenObject", "CloseObject")
ACTIONS = (*LOW_LEVEL, "GoToPosition", "GoToObject", *OBJECT_ACTIONS, "Done")


@dataclass(frozen=True)
class Action:
    """One action of one agent.

    point: world point (x, y, z) naming the target object; pixel: (u, v) = (column, row) in the ego's last frame;
    position/heading_deg/horizon_deg: the GoToPosition goal (x, y) metres, optional final heading and horizon;
    object_id: a ground-truth id, accepted only in privileged calls (external agent, expert).
    """

    name: str
    agent: str = "ego"
    point: tuple[float, float, float] | None = None
    pixel: tuple[int, int] | None = None
    position: tuple[float, float] | None = None
    heading_deg: float | None = None
    horizon_deg: float | None = None
    object_id: str | None = None

    def __post_init__(self):
        if self.name not in ACTIONS:
            raise ValueError(f"unknown action '{self.name}' (one of {', '.join(ACTIONS)})")
        if self.agent not in ("ego", "human"):
            raise ValueError(f"unknown agent '{self.agent}' (ego or human)")


@dataclass(frozen=True)
class ActionResult:
    success: bool
    reason: str = ""  # empty on success


OK = ActionResult(True)


def fail(reason: str) -> ActionResult:
    return ActionResult(False, reason)


class Rules:
    """Resolves targets and checks/applies object interactions on a World."""

    def __init__(self, world: World):
        self.world = world
        m = world.model
        self._aabb_local = m.geom_aabb.reshape(-1, 6) if m.geom_aabb.ndim == 1 else m.geom_aabb

    # ---- geometry -------------------------------------------------------------------------------------------

    def object_aabb(self, obj_id: str) -> tuple[np.ndarray, np.ndarray]:
        """World-frame axis-aligned box (lo, hi) around an object's visual geoms."""
        d = self.world.data
        geoms = [g for g in self.world.catalog[obj_id].geoms if self.world.model.geom_group[g] < 2]
        geoms = geoms or self.world.catalog[obj_id].geoms
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        for g in geoms:
            c, h = self._aabb_local[g, :3], self._aabb_local[g, 3:]
            r = d.geom_xmat[g].reshape(3, 3)
            center = d.geom_xpos[g] + r @ c
            ext = np.abs(r) @ h
            lo, hi = np.minimum(lo, center - ext), np.maximum(hi, center + ext)
        return lo, hi

    def horizontal_distance(self, agent: str, obj_id: str) -> float:
        lo, hi = self.object_aabb(obj_id)
        p = self.world.agent_xy(agent)
        q = np.clip(p, lo[:2], hi[:2])
        return float(np.hypot(*(p - q)))

    # ---- targets --------------------------------------------------------------------------------------------

    def resolve(self, action: Action, seg_objects: np.ndarray | None, *, receptacle: bool = False,
                privileged: bool = False) -> tuple[str | None, str]:
        """The object an action names, or (None, reason)."""
        cat = self.world.catalog
        if action.object_id is not None:
            if not privileged:
                raise PermissionError("object ids are ground truth: only the external agent and the expert use them")
            if action.object_id not in cat:
                return None, f"no object '{action.object_id}'"
            return action.object_id, ""
        if action.pixel is not None:
            if seg_objects is None:
                return None, "no frame to point into"
            u, v = action.pixel
            h, w = seg_objects.shape
            if not (0 <= u < w and 0 <= v < h):
                return None, f"pixel ({u}, {v}) is outside the {w}x{h} frame"
            k = int(seg_objects[v, u])
            oid = cat.ids[k] if k >= 0 else None
            if oid is None or cat[oid].role in ("structure", "agent"):
                return None, "no object at the target"
            return oid, ""
        if action.point is not None:
            p = np.asarray(action.point, dtype=float)
            best, best_key = None, (0.05, 0.0)
            for e in cat.entries.values():
                if e.role not in ("carrier", "carried") or (receptacle and not e.surfaces):
                    continue
                lo, hi = self.object_aabb(e.id)
                dist = float(np.linalg.norm(p - np.clip(p, lo, hi)))
                key = (dist, float(np.prod(hi - lo)))
                if dist <= 0.05 and (best is None or key < best_key):
                    best, best_key = e.id, key
            return (best, "") if best else (None, "no object at the target")
        return None, "no target given (point or pixel)"

    def check_reach(self, agent: str, obj_id: str, seg_objects: np.ndarray | None) -> ActionResult:
        if self.horizontal_distance(agent, obj_id) > INTERACT_M:
            return fail("too far")
        if agent == "ego":
            k = self.world.catalog.index[obj_id]
            if seg_objects is None or np.count_nonzero(seg_objects == k) < MIN_VISIBLE_PX:
                return fail("not visible")
        return OK

    # ---- interactions ---------------------------------------------------------------------------------------

    def pickup(self, agent: str, obj_id: str) -> ActionResult:
        w = self.world
        e = w.catalog[obj_id]
        if not e.info.pickupable:
            return fail("not pickupable")
        if w.held_by(agent) is not None:
            return fail("hand not empty")
        if obj_id in w.holder:
            return fail("held by someone else")
        if w.enclosing_closed(obj_id) is not None:
            return fail("inside a closed receptacle")
        w.pick(agent, obj_id)
        return OK

    def put(self, agent: str, receptacle: str) -> ActionResult:
        w = self.world
        held = w.held_by(agent)
        if held is None:
            return fail("hand empty")
        rec = w.catalog[receptacle]
        if not rec.surfaces:
            return fail("not a receptacle")
        if receptacle == held or receptacle in w.contents(held):
            return fail("cannot put an object into itself")
        if not can_place(w.catalog[held].category, rec.category):
            prep = "in" if rec.info.receptacle != "on" else "on"
            return fail(f"{w.catalog[held].category} does not go {prep} {rec.category}")
        if rec.info.openable and not w.is_open(receptacle):
            return fail("receptacle closed")
        if receptacle in w.holder:
            return fail("receptacle is held")
        if not w.place(agent, receptacle):
            return fail("no free space")
        return OK

    def open_close(self, obj_id: str, want_open: bool) -> ActionResult:
        w = self.world
        if not w.is_openable(obj_id):
            return fail("not openable")
        if w.is_open(obj_id) == want_open:
            return fail("already open" if want_open else "already closed")
        if obj_id in w.holder:
            return fail("held")
        w.set_open(obj_id, want_open)
        return OK

    # ---- ground-truth navigation targets (external agent, expert) -------------------------------------------

    def facing(self, cell, obj_id: str) -> tuple[int, float]:
        """Heading (multiple of 90) and snapped horizon that point the ego camera at the object from ``cell``."""
        lo, hi = self.object_aabb(obj_id)
        target = (lo + hi) / 2
        x, y = self.world.scene.grid.center(*cell)
        dx, dy = target[0] - x, target[1] - y
        heading = int(round(np.degrees(np.arctan2(dy, dx)) / 90.0)) % 4 * 90
        pitch = np.degrees(np.arctan2(1.5 - target[2], max(np.hypot(dx, dy), 1e-6)))
        horizon = float(np.clip(round(pitch / LOOK_STEP_DEG) * LOOK_STEP_DEG, -30, 60))
        return heading, horizon

    def sees(self, cell, obj_id: str, *, facing: str | None = None) -> bool:
        """Ray test from the ego camera at ``cell`` to points of the object; the camera faces the object, or the
        object ``facing`` when given (what the ego sees of ``obj_id`` while it looks at something else)."""
        w = self.world
        heading, horizon = self.facing(cell, facing or obj_id)
        x, y = w.scene.grid.center(*cell)
        cam = np.array([x + 0.02 * np.cos(np.radians(heading)), y + 0.02 * np.sin(np.radians(heading)), 1.5])
        lo, hi = self.object_aabb(obj_id)
        fwd = np.array([np.cos(np.radians(heading)), np.sin(np.radians(heading))])
        mine = set(w.catalog[obj_id].geoms)
        geomgroup = np.array([1, 1, 0, 0, 0, 0], dtype=np.uint8)
        gid = np.zeros(1, dtype=np.int32)
        c = (lo + hi) / 2
        for p in (c, [c[0], c[1], hi[2] - 0.01], [lo[0] + 0.02, c[1], c[2]], [hi[0] - 0.02, c[1], c[2]]):
            v = np.asarray(p, dtype=float) - cam
            horiz = np.hypot(v[0], v[1])
            along = v[:2] @ fwd
            if along <= 0 or abs(np.degrees(np.arctan2(v[:2] @ [-fwd[1], fwd[0]], along))) > 42:
                continue
            pitch = np.degrees(np.arctan2(-v[2], horiz))
            if abs(pitch - horizon) > 42:
                continue
            mujoco.mj_ray(w.model, w.data, cam, v / np.linalg.norm(v), geomgroup, 1, -1, gid)
            if int(gid[0]) in mine:
                return True
        return False

    def near_cells(self, obj_id: str, cells) -> list:
        """The cells (of ``cells``, in their order) within GOTO_OBJECT_M, horizontally, of the object's box: where
        GoToObject may stop."""
        grid = self.world.scene.grid
        lo, hi = self.object_aabb(obj_id)
        pts = np.array([grid.center(*c) for c in cells]).reshape(-1, 2)
        d = np.hypot(*(pts - np.clip(pts, lo[:2], hi[:2])).T)
        return [c for c, dist in zip(cells, d, strict=True) if dist <= GOTO_OBJECT_M]

    def view_cells(self, obj_id: str) -> list:
        """The standing cells of GoToObject's rule for the ego: free cells near the object (:meth:`near_cells`)
        from which its camera, facing it, sees it."""
        return [c for c in self.near_cells(obj_id, self.world.scene.grid.free_cells()) if self.sees(c, obj_id)]

    def seen_from_place(self, obj_id: str, place_id: str) -> bool:
        """Whether ``obj_id`` is in view (ray test) from any of the ego's standing cells at ``place_id`` while the
        camera faces the place: can a look at the old place see where the object is now."""
        return any(self.sees(c, obj_id, facing=place_id) for c in self.view_cells(place_id))
