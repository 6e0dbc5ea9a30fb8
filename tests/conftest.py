"""Shared fixtures: the tiny two-receptacle room and an environment over it; a per-session exploration cache."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

import hitmem_cli.sim.camera  # noqa: F401  (chooses the GL backend before any test module imports mujoco)
import hitmem_cli.sim.scene

DATA = Path(__file__).parent / "data"

# the suite loads the same scenes hundreds of times across its modules: keep every build of a test process (about
# 250 MB of compressed copies a worker) instead of a run's 64 MB, so each scene is composed once per worker
hitmem_cli.sim.scene.MEMO_BYTES = 512 << 20


@pytest.fixture(scope="session", autouse=True)
def _session_cache_dir(tmp_path_factory):
    """Every test's on-disk exploration cache is one temp folder per session: never ~/.cache, never stale. Under
    pytest-xdist the workers share it (its writes are atomic), so a scene's exploration is made once per run."""
    old = os.environ.get("HITMEM_CACHE_DIR")
    if os.environ.get("PYTEST_XDIST_WORKER"):
        shared = tmp_path_factory.getbasetemp().parent / "hitmem-cache"
        shared.mkdir(exist_ok=True)
        os.environ["HITMEM_CACHE_DIR"] = str(shared)
    else:
        os.environ["HITMEM_CACHE_DIR"] = str(tmp_path_factory.mktemp("hitmem-cache"))
    yield
    if old is None:
        os.environ.pop("HITMEM_CACHE_DIR", None)
    else:
        os.environ["HITMEM_CACHE_DIR"] = old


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
