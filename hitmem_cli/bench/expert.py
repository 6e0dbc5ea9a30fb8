"""Expert demonstrations: ground-truth GoToObject and manipulation, which define the minimum execution steps.

``compose_expert`` writes the expert's high-level sequence for a task by acting it out: for each gold sub-goal it
goes to the target with GoToObject (the human may have moved it: the expert knows where it is now), opens a closed
receptacle it must reach into, and acts. ``replay_expert`` executes a committed sequence and is the ``expert``
method of ``hitmem run``; its low-level step count is the task's ``expert_steps`` (L* in SPL). This module reads
ground truth by design; methods never import it.
"""

from __future__ import annotations

import numpy as np

from ..sim.actions import Action
from ..sim.env import DynaEnv
from .episode import Episode, EpisodeResult, Stopwatch
from .spec import TaskSpec

LOOKS = ("LookUp", "LookDown")


class ExpertError(RuntimeError):
    """The expert could not carry out a sub-goal (a task the benchmark must not contain)."""


def _act(ep: Episode, name: str, oid: str, block: list) -> dict:
    """One expert action, recorded in ``block``; camera tilts name the object they look for."""
    action = Action(name) if name in LOOKS else Action(name, object_id=oid)
    _, _, _, _, info = ep.step(action, privileged=True)
    block.append((name, oid))
    return info


def _reach_into(ep: Episode, oid: str, block: list) -> None:
    """Open whatever closed receptacle encloses ``oid`` (outermost first)."""
    w = ep.env.world
    while (closed := w.enclosing_closed(oid)) is not None:
        _act(ep, "GoToObject", closed, block)
        info = _act(ep, "OpenObject", closed, block)
        if not info["success"]:
            raise ExpertError(f"expert: OpenObject {closed}: {info['reason']}")


def _do(ep: Episode, name: str, oid: str, block: list, *, go: bool = True) -> None:
    """GoToObject (unless already there) then act; when the target is not in view, tilt the camera and retry.
    When the human moved the target on the way (an ``at_step`` burst between the walk and the action), the
    expert walks again, as an agent with ground truth would."""
    if go:
        _act(ep, "GoToObject", oid, block)
    where = ep.env.world.position(oid)
    info = _act(ep, name, oid, block)
    if not info["success"] and float(np.linalg.norm(ep.env.world.position(oid) - where)) > 0.05:
        _act(ep, "GoToObject", oid, block)
        info = _act(ep, name, oid, block)
    if not info["success"] and info["reason"] == "not visible":
        for look in ("LookDown", "LookUp", "LookUp"):  # horizon +30, then -30 from the start
            _act(ep, look, oid, block)
            info = _act(ep, name, oid, block)
            if info["success"]:
                break
    if not info["success"]:
        raise ExpertError(f"expert: {name} {oid}: {info['reason']}")


def compose_expert(env: DynaEnv, task: TaskSpec) -> tuple[list[list[tuple[str, str]]], int]:
    """Act the task out with ground truth; returns the expert blocks (one per sub-goal) and the steps they took.
    A failure names its cause: a burst of the human's script that failed comes first (a put the placement rules
    refuse leaves the object in the human's hand, and the expert then fails with "held by someone else")."""
    ep = Episode(env, task)
    try:
        return _compose(ep, env, task)
    except ExpertError:
        k = next((i for i, b in enumerate(ep.bursts) if not b.ok), None)
        if k is None:
            raise
        raise ExpertError(f"external_agent[{k}].actions: {ep.bursts[k].reason}") from None


def _compose(ep: Episode, env: DynaEnv, task: TaskSpec) -> tuple[list[list[tuple[str, str]]], int]:
    w = env.world
    blocks = []
    for sg in task.subgoals:
        verb, *cats = sg
        ids = [task.targets[c] for c in cats]
        block: list[tuple[str, str]] = []
        if verb == "Pick":
            _reach_into(ep, ids[0], block)
            _do(ep, "PickupObject", ids[0], block)
        elif verb == "Put":
            rec = ids[1]
            opened = False
            if w.catalog[rec].info.openable and not w.is_open(rec):
                _reach_into(ep, rec, block)
                _act(ep, "GoToObject", rec, block)
                if not _act(ep, "OpenObject", rec, block)["success"]:
                    raise ExpertError(f"expert: OpenObject {rec}: cannot open")
                opened = True
            _do(ep, "PutObject", rec, block, go=not opened)
        elif verb in ("Open", "Close"):
            if verb == "Open" and w.is_open(ids[0]):
                pass  # already open (the human left it so): nothing to do
            else:
                _do(ep, f"{verb}Object", ids[0], block)
        blocks.append(block)
        ep.subgoal_done()
    ep.step(Action("Done"))
    return blocks, ep.steps


def replay_expert(env: DynaEnv, task: TaskSpec, *, seed: int = 0, level: str = "clear") -> EpisodeResult:
    """Execute the task's committed expert sequence; the result's steps are the minimum execution steps."""
    clock = Stopwatch()
    ep = Episode(env, task)
    # the sequence is replayed as composed, failed tries included (a look-around retry is part of it); the
    # goal check at the end is the verdict
    for block in task.expert:
        for name, oid in block:
            action = Action(name) if name in LOOKS else Action(name, object_id=oid)
            ep.step(action, privileged=True)
        ep.subgoal_done()
    ep.step(Action("Done"))
    return ep.finish("expert", seed, level, wall_s=clock.seconds, failure="expert did not reach the goal")


def run_episode(env: DynaEnv, task: TaskSpec, *, seed: int = 0, level: str = "clear", **options) -> EpisodeResult:
    """The ``expert`` method of ``hitmem run``: the committed demonstration (it needs no instruction, planner or
    perception: ``options`` are ignored)."""
    del options
    return replay_expert(env, task, seed=seed, level=level)
