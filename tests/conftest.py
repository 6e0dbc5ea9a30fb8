"""Shared fixtures: the tiny two-receptacle room and an environment over it."""

from __future__ import annotations

from pathlib import Path

import pytest

import hitmem_cli.sim.camera  # noqa: F401  (chooses the GL backend before any test module imports mujoco)

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="session")
def tiny_scene():
    from hitmem_cli.sim.scene import build_scene
    from hitmem_cli.sim.spec import load_scene_file

    return build_scene(load_scene_file(DATA / "tiny_room.yaml"))


@pytest.fixture()
def tiny_env(tiny_scene):
    from hitmem_cli.sim.env import DynaEnv

    env = DynaEnv(tiny_scene)
    env.reset()
    yield env
    env.close()
