"""DynaEnv: a Gymnasium-shaped environment over a scene: reset, step, the shared clock, frames after every tick.

One tick is one low-level action of any agent. After every tick the ego camera renders (RGB only when asked
for), so whatever the external agent does in view is seen. ``step`` returns the observation after the action and,
in ``info["frames"]``, the observations of every tick the action took (a GoToPosition of 7 steps gives 7).
Observations carry what a robot has: images, intrinsics, its own camera pose, the clock, whether its action
worked. The segmentation image holds per-pixel instance indices with a category label per index (the stand-in for
a Grounded-SAM detector); ``perception/`` must turn these into detections without simulator ids.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from .actions import LOOK_STEP_DEG, OBJECT_ACTIONS, Action, ActionResult, Rules, fail
from .camera import Renderer
from .navigation import ACTIONS as NAV_ACTIONS
from .navigation import execute, plan
from .scene import EGO_CAMERA, Scene, load_scene
from .world import World

_DH = {"RotateLeft": 90, "RotateRight": -90}


@dataclass(frozen=True)
class Observation:
    """What the ego sees after one tick. Arrays (H, W[, 3]); metres; world frame for the camera pose.

    seg: int32 instance index per pixel (-1 background); labels[k] is the detector's category for index k.
    """

    rgb: np.ndarray | None
    depth: np.ndarray
    seg: np.ndarray
    labels: tuple[str, ...]
    intrinsics: np.ndarray
    cam_pos: np.ndarray
    cam_rot: np.ndarray
    tick: int
    ego_pose: tuple[float, float, int, float]  # x, y, heading_deg, horizon_deg
    holding: bool
    last_action: str = ""
    last_success: bool = True
    last_reason: str = ""


@dataclass
class StepLog:
    """Per-episode accounting: ego steps and the global tick count."""

    ego_steps: int = 0
    ticks: int = 0
    failures: dict[str, int] = field(default_factory=dict)


class DynaEnv:
    """Reset/step environment over one scene (by name, path or a built Scene)."""

    def __init__(self, scene: str | Scene, *, width: int = 400, height: int = 400, fov_deg: float = 90.0,
                 render_rgb: bool = True, shadows: bool = False, frames: bool = True):
        """``frames=False``: a blind environment for ground-truth checks that read no image (replaying an expert
        to its goal and step count, ``hitmem validate``): every observation has the pose and an empty frame
        (depth 0, no segment), and only the ego's object actions render the segmentation they need to decide
        what it can act on (the same frame: nothing moves between a tick and the next action)."""
        self.scene = scene if isinstance(scene, Scene) else load_scene(scene)
        self.world = World(self.scene)
        model = self.world.model
        model.cam_fovy[model.camera(EGO_CAMERA).id] = fov_deg
        self.rules = Rules(self.world)
        self.render_rgb, self.frames = render_rgb, frames
        self._renderer = Renderer(model, width=width, height=height, camera=EGO_CAMERA, shadows=shadows)
        self._labels = tuple(e.category for e in (self.scene.catalog[i] for i in self.scene.catalog.ids))
        self.log = StepLog()
        self._last: Observation | None = None
        self.rendered, self.render_s = 0, 0.0  # frames rendered by ticks and their seconds, over the env's life

    # ---- gym API --------------------------------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[Observation, dict]:
        """Restore the scene's initial state. options: ``ego_pose`` / ``human_pose`` = (x, y, heading[, horizon])."""
        del seed  # the simulator is deterministic; randomness lives in perception and methods
        self.world.reset()
        options = options or {}
        ego, human = options.get("ego_pose"), options.get("human_pose")
        if ego is not None and human is not None and self.scene.grid.cell_of(*ego[:2]) == \
                self.scene.grid.cell_of(*human[:2]):
            raise ValueError(f"ego_pose and human_pose: both at ({ego[0]}, {ego[1]})")
        if human is not None:  # the human first: the ego may start where the human's default spawn is
            self._place_agent("human", human)
        if ego is not None:
            self._place_agent("ego", ego)
        self.log = StepLog()
        obs = self._observe("Reset", ActionResult(True))
        return obs, {}

    def step(self, action: Action, *, privileged: bool = False, max_steps: int | None = None):
        """Run one action; returns (obs, reward, terminated, truncated, info) with info["frames"]. ``max_steps``: a
        GoTo's walk stops after this many low-level steps and fails with "step limit" (the episode's budget)."""
        if action.agent == "human":
            privileged = True  # the external agent is scripted with ground truth
        frames: list[Observation] = []
        if action.name in ("GoToPosition", "GoToObject"):
            result = self._goto(action, frames, privileged, max_steps)
        elif action.name in NAV_ACTIONS or action.name in ("LookUp", "LookDown"):
            result = self._low_level(action.agent, action.name)
            frames.append(self._tick(action, result))
        elif action.name in OBJECT_ACTIONS:
            result = self._interact(action, privileged)
            frames.append(self._tick(action, result))
        else:  # Done
            result = ActionResult(True)
            frames.append(self._tick(action, result))
        if not result.success:
            self.log.failures[result.reason] = self.log.failures.get(result.reason, 0) + 1
        obs = frames[-1] if frames else self._last  # a GoTo that is already there costs no step
        info = {"success": result.success, "reason": result.reason, "steps": len(frames), "frames": frames}
        return obs, 0.0, action.name == "Done" and action.agent == "ego", False, info

    def close(self) -> None:
        self._renderer.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    @property
    def last_observation(self) -> Observation | None:
        return self._last

    def peek_seg(self) -> np.ndarray:
        """The ego camera's object segmentation of the world as it is now, without a tick or an observation (for
        ground-truth tools that move the ego camera around and put it back, as the probes do)."""
        return self._renderer.render(self.world.data, rgb=False, depth=False,
                                     seg_map=self.scene.catalog.geom_object).geom_ids

    def advance_clock(self, ego_steps: int) -> Observation:
        """Replay a cached ego-only stretch (a pre-exploration that returned to its start pose): the world is as
        it was, so only the clock and the ego's step count move on. Returns the observation at the new tick."""
        if ego_steps < 0:
            raise ValueError(f"ego_steps must be >= 0, got {ego_steps}")
        self.log.ego_steps += ego_steps
        self.log.ticks += ego_steps
        return self._observe(self._last.last_action if self._last else "Reset", ActionResult(True))

    # ---- internals ------------------------------------------------------------------------------------------

    def _place_agent(self, agent: str, pose) -> None:
        grid = self.scene.grid
        cell = grid.cell_of(pose[0], pose[1])
        other = "human" if agent == "ego" else "ego"
        if not grid.in_bounds(*cell) or not grid.is_free(*cell):
            raise ValueError(f"{agent}_pose: ({pose[0]}, {pose[1]}) is not a free grid point in {self.scene.name}")
        if cell == self.world.agents[other].cell:
            raise ValueError(f"{agent}_pose: ({pose[0]}, {pose[1]}) is where the {other} stands")
        self.world.set_agent(agent, cell, int(pose[2]) % 360)
        if agent == "ego" and len(pose) > 3:
            self.world.set_horizon(pose[3])

    def _blocked(self, agent: str) -> set:
        return {self.world.agents["human" if agent == "ego" else "ego"].cell}

    def _low_level(self, agent: str, name: str) -> ActionResult:
        w = self.world
        st = w.agents[agent]
        if name == "MoveAhead":
            i, j, h = execute((*st.cell, st.heading), ["MoveAhead"])
            grid = self.scene.grid
            if not grid.in_bounds(i, j) or not grid.is_free(i, j) or (i, j) in self._blocked(agent):
                return fail("blocked")
            w.set_agent(agent, (i, j), h)
        elif name in _DH:
            w.set_agent(agent, st.cell, st.heading + _DH[name])
        else:
            if agent != "ego":
                return fail("only the ego has a camera to tilt")
            target = st.horizon + (LOOK_STEP_DEG if name == "LookDown" else -LOOK_STEP_DEG)
            if not -30.0 - 1e-6 <= target <= 60.0 + 1e-6:
                return fail("horizon limit")
            w.set_horizon(target)
        return ActionResult(True)

    def _goto(self, action: Action, frames: list, privileged: bool, max_steps: int | None = None) -> ActionResult:
        w, grid = self.world, self.scene.grid
        agent = action.agent
        st = w.agents[agent]
        blocked = self._blocked(agent)
        reach = grid.reachable(st.cell, blocked)
        horizon = action.horizon_deg
        if action.name == "GoToObject":
            if not privileged:
                raise PermissionError("GoToObject uses ground truth: only the external agent and the expert may use it")
            obj = action.object_id
            if obj not in w.catalog:
                frames.append(self._tick(action, fail(f"no object '{obj}'")))
                return fail(f"no object '{obj}'")
            near = self.rules.near_cells(obj, sorted(reach))
            if agent == "ego":
                seen = [c for c in near if self.rules.sees(c, obj)]
                near = seen or near
            goals = {c: self.rules.facing(c, obj)[0] for c in near}
        else:
            if action.position is None:
                frames.append(self._tick(action, fail("no position given")))
                return fail("no position given")
            cell = grid.nearest_free(*action.position, blocked=blocked)
            cell = cell if cell in reach else self._nearest_in(reach, action.position)
            goals = {cell: int(action.heading_deg) % 360} if action.heading_deg is not None else {cell: None}
        actions = None
        if goals:
            headings = {c: h for c, h in goals.items() if h is not None}
            actions = plan(grid, (*st.cell, st.heading), list(goals), blocked=blocked, goal_headings=headings or None)
        if actions is None:
            frames.append(self._tick(action, fail("unreachable")))
            return fail("unreachable")
        for name in actions:
            if max_steps is not None and len(frames) >= max_steps:
                return fail("step limit")
            r = self._low_level(agent, name)
            frames.append(self._tick(Action(name, agent=agent), r))
            if not r.success:
                return r
        if agent == "ego":
            if action.name == "GoToObject" and horizon is None:
                horizon = self.rules.facing(w.agents["ego"].cell, action.object_id)[1]
            while horizon is not None and abs(w.agents["ego"].horizon - horizon) > 1e-6:
                if max_steps is not None and len(frames) >= max_steps:
                    return fail("step limit")
                name = "LookDown" if horizon > w.agents["ego"].horizon else "LookUp"
                r = self._low_level("ego", name)
                frames.append(self._tick(Action(name), r))
                if not r.success:
                    return r
        return ActionResult(True)

    def _nearest_in(self, cells, xy):
        pts = sorted(cells, key=lambda c: (np.hypot(*(np.array(self.scene.grid.center(*c)) - xy)), c))
        return pts[0] if pts else None

    def _interact(self, action: Action, privileged: bool) -> ActionResult:
        seg = None
        if self._last is not None and action.agent == "ego":  # what the ego sees decides what it can act on
            seg = self._last.seg if self.frames else self.peek_seg()  # blind: render that frame's segments now
        target, why = self.rules.resolve(action, seg, receptacle=action.name == "PutObject", privileged=privileged)
        if target is None:
            return fail(why)
        r = self.rules.check_reach(action.agent, target, seg)
        if not r.success:
            return r
        if action.name == "PickupObject":
            return self.rules.pickup(action.agent, target)
        if action.name == "PutObject":
            return self.rules.put(action.agent, target)
        return self.rules.open_close(target, action.name == "OpenObject")

    def _tick(self, action: Action, result: ActionResult) -> Observation:
        self.log.ticks += 1
        if action.agent == "ego":
            self.log.ego_steps += 1
        return self._observe(action.name, result)

    def _observe(self, name: str, result: ActionResult) -> Observation:
        if self.frames:
            t0 = time.perf_counter()
            view = self._renderer.render(self.world.data, rgb=self.render_rgb, seg_map=self.scene.catalog.geom_object)
            self.rendered, self.render_s = self.rendered + 1, self.render_s + time.perf_counter() - t0
        else:
            view = self._renderer.blank(self.world.data)
        seg = view.geom_ids  # object indices: seg_map folded them in
        st = self.world.agents["ego"]
        x, y = self.scene.grid.center(*st.cell)
        obs = Observation(view.rgb, view.depth, seg, self._labels, view.intrinsics, view.cam_pos, view.cam_rot,
                          self.log.ticks, (x, y, st.heading, st.horizon), st.held is not None, name,
                          result.success, result.reason)
        self._last = obs
        return obs
