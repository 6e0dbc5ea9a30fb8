"""Backend choice: MUJOCO_GL respected, EGL by default, OSMesa fallback, one clear error when nothing works."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from hitmem_cli.sim import gl

_RENDER = ("from hitmem_cli.sim.env import DynaEnv\n"
           "env = DynaEnv('tests/data/tiny_room.yaml'); obs, _ = env.reset()\n"
           "import os; print(os.environ['MUJOCO_GL'], int(obs.depth.max() > 0), int(obs.rgb.std() > 1))\n")
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _run(code: str, **env):
    base = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                       env={**base, **env}, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    return r.stdout.split()


def test_default_picks_a_working_backend_even_if_mujoco_was_imported_first():
    assert _run("import mujoco\n" + _RENDER)[-2:] == ["1", "1"]


@pytest.mark.parametrize("backend", ["egl", "osmesa"])
def test_mujoco_gl_is_respected(backend):
    if gl.probe(backend) is not None:
        pytest.skip(f"{backend} does not work on this machine")
    assert _run(_RENDER, MUJOCO_GL=backend) == [backend, "1", "1"]


def test_no_backend_gives_one_error_naming_the_packages(monkeypatch):
    monkeypatch.delenv("MUJOCO_GL", raising=False)
    monkeypatch.setattr(gl, "_failure", None)
    monkeypatch.setattr(gl, "probe", lambda backend, timeout_s=60.0: f"{backend} broken")
    gl.configure()
    with pytest.raises(gl.RenderBackendError) as e:
        gl.require_backend()
    msg = str(e.value)
    assert "\n" not in msg and "libosmesa6" in msg and "libegl1" in msg and "egl broken" in msg
