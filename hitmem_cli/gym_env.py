"""The Dyna benchmark as a Gymnasium environment, so an agent written for Gymnasium can run it.

``DynaGymEnv(tasks="smoke")`` cycles through the selected tasks (or ``reset(options={"task": id})`` picks one). An
episode is a :class:`~hitmem_cli.bench.episode.Episode`: the external agent's script fires at its triggers, the
ego has the task's step limit (500; scaled with the house from benchmark version 4 on, ``bench.protocol``;
``max_steps`` overrides it), and the verdict is ground truth.

- Observation (``spaces.Dict``): ``rgb`` (H, W, 3) uint8, ``depth`` (H, W) float32 metres (0 = no hit),
  ``semantic`` (H, W) int32 category index per pixel (into :data:`LABELS`, -1 background: a detector's output,
  no instance ids), ``pose`` (x, y, heading deg, horizon deg) float32, ``holding`` 0/1.
Also registered as ``gymnasium.make("hitmem/Dyna-v1", tasks="smoke")``.

- Action (``spaces.Dict``): ``verb`` Discrete over :data:`VERBS` and ``pixel`` (u, v) the object actions aim at
  (ignored by the others).
- Reward: the change in the fraction of goal conditions met (so a finished task has summed to 1); ``terminated`` on
  Done, ``truncated`` at the step limit. ``info``: the instruction (``level`` wording), goal conditions met and
  total, success, the last action's result.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .bench.episode import Episode, goal_status
from .sim.actions import Action
from .vocabulary import CATEGORIES

VERBS = ("MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown", "PickupObject", "PutObject", "OpenObject",
         "CloseObject", "Done")
LABELS = tuple(sorted(CATEGORIES))
MAX_DEPTH_M = 100.0  # no scene is this deep


class DynaGymEnv(gym.Env):
    """Gymnasium view of Dyna tasks (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, tasks: str = "smoke", *, level: str = "clear", size: int = 400,
                 max_steps: int | None = None, render_mode: str | None = None):
        from .bench.runner import load_tasks

        self.tasks = load_tasks(tasks)
        self.level, self.size, self.max_steps, self.render_mode = level, size, max_steps, render_mode
        self._envs: dict = {}
        self._next = 0
        self._label_index = {c: i for i, c in enumerate(LABELS)}
        h = w = size
        self.observation_space = spaces.Dict({
            "rgb": spaces.Box(0, 255, (h, w, 3), np.uint8),
            "depth": spaces.Box(0.0, MAX_DEPTH_M, (h, w), np.float32),
            "semantic": spaces.Box(-1, len(LABELS) - 1, (h, w), np.int32),
            "pose": spaces.Box(np.array([-1e3, -1e3, 0, -30], np.float32), np.array([1e3, 1e3, 270, 60], np.float32),
                               dtype=np.float32),
            "holding": spaces.Discrete(2),
        })
        self.action_space = spaces.Dict({"verb": spaces.Discrete(len(VERBS)),
                                         "pixel": spaces.MultiDiscrete([w, h])})
        self.ep: Episode | None = None

    def _env(self, scene: str):
        from .sim.env import DynaEnv

        if scene not in self._envs:
            self._envs[scene] = DynaEnv(scene, width=self.size, height=self.size, render_rgb=True)
        return self._envs[scene]

    def _obs(self, o) -> dict:
        lut = np.array([self._label_index.get(lab, -1) for lab in o.labels] + [-1], np.int32)
        return {"rgb": np.asarray(o.rgb, np.uint8), "depth": np.clip(o.depth, 0.0, MAX_DEPTH_M).astype(np.float32),
                "semantic": lut[np.where(o.seg < 0, len(o.labels), o.seg)],
                "pose": np.array(o.ego_pose, np.float32), "holding": int(o.holding)}

    def _info(self, **extra) -> dict:
        status = goal_status(self.ep.env, self.ep.task.goal)
        return {"task": self.ep.task.id, "instruction": getattr(self.ep.task.instructions, self.level),
                "goal_met": int(sum(status)), "goal_total": len(status), "success": all(status), **extra}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        options = options or {}
        if "task" in options:
            by_id = {t.id: t for t in self.tasks}
            if options["task"] not in by_id:
                raise ValueError(f"options.task: '{options['task']}' is not among {', '.join(by_id)}")
            task = by_id[options["task"]]
        else:
            task = self.tasks[self._next % len(self.tasks)]
            self._next += 1
        self.ep = Episode(self._env(task.scene), task, max_steps=self.max_steps)
        info = self._info()
        self._met = info["goal_met"]
        return self._obs(self.ep.obs), info

    def step(self, action):
        verb = VERBS[int(action["verb"])]
        u, v = (int(x) for x in action["pixel"])
        act = Action(verb, pixel=(u, v)) if verb in VERBS[5:9] else Action(verb)
        _, _, terminated, _, res = self.ep.step(act)
        info = self._info(action=verb, action_success=res["success"], reason=res["reason"])
        reward = (info["goal_met"] - self._met) / max(1, info["goal_total"])
        self._met = info["goal_met"]
        truncated = self.ep.out_of_steps and not terminated
        return self._obs(self.ep.obs), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        return None if self.ep is None else np.asarray(self.ep.obs.rgb)

    def close(self):
        for env in self._envs.values():
            env.close()
        self._envs.clear()


gym.register("hitmem/Dyna-v1", entry_point="hitmem_cli.gym_env:DynaGymEnv")
