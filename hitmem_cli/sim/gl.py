"""Choosing the OpenGL backend for offscreen rendering, before MuJoCo is imported.

MuJoCo binds its default GL backend when ``mujoco`` is first imported (the ``MUJOCO_GL`` variable), so the choice is
made before that where possible, and our renderer takes the chosen backend's context class directly (so a script
that imported ``mujoco`` first still renders). A ``MUJOCO_GL`` already set is respected. Otherwise EGL is tried
(Mesa's llvmpipe on a CPU, the NVIDIA driver on a GPU), then OSMesa, each in a short subprocess so a failing driver
cannot break this process; the winner is written to ``MUJOCO_GL`` so worker processes inherit it without probing
again. If neither works, :func:`require_backend` raises one clear error naming the packages to install.
"""

from __future__ import annotations

import os
import subprocess
import sys

from ..errors import HitmemError

_PROBE = ("import os; os.environ['MUJOCO_GL'] = {b!r}\n"
          "from mujoco.rendering.classic.gl_context import GLContext\n"
          "c = GLContext(8, 8); c.make_current(); c.free()\n")
_PACKAGES = {"egl": "libegl1 libegl-mesa0 libgl1-mesa-dri", "osmesa": "libosmesa6"}
_failure: str | None = None


class RenderBackendError(HitmemError, RuntimeError):
    """No offscreen OpenGL backend works on this machine."""


def probe(backend: str, timeout_s: float = 60.0) -> str | None:
    """None if ``backend`` can create a context, else the last line of its error."""
    try:
        r = subprocess.run([sys.executable, "-c", _PROBE.format(b=backend)], capture_output=True, text=True,
                           timeout=timeout_s, env={**_clean_env(), "MUJOCO_GL": backend})
    except subprocess.TimeoutExpired:
        return "timed out"
    if r.returncode == 0:
        return None
    lines = [ln for ln in r.stderr.strip().splitlines() if ln.strip()]
    return lines[-1] if lines else f"exit code {r.returncode}"


def _clean_env() -> dict[str, str]:
    # PYOPENGL_PLATFORM is set by whichever backend this process loaded; a probe of another must not inherit it
    return {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}


def configure() -> str:
    """Set ``MUJOCO_GL`` if unset: ``egl`` when it works, else ``osmesa``; returns the backend in use."""
    global _failure
    if os.environ.get("MUJOCO_GL"):
        return os.environ["MUJOCO_GL"]
    errors = {}
    for backend in ("egl", "osmesa"):
        err = probe(backend)
        if err is None:
            os.environ["MUJOCO_GL"] = backend
            return backend
        errors[backend] = err
    _failure = "; ".join(f"{b}: {e}" for b, e in errors.items())
    os.environ["MUJOCO_GL"] = "egl"  # so the import does not try a window system; rendering will raise
    return ""


def context_class():
    """The GLContext class of the chosen backend, imported directly, so rendering works even when ``mujoco`` was
    imported (and bound its default, a window system) before this module chose."""
    backend = require_backend()
    if backend == "egl":
        from mujoco.egl import GLContext
    elif backend == "osmesa":
        from mujoco.osmesa import GLContext
    else:
        from mujoco.rendering.classic.gl_context import GLContext
    return _owned(GLContext)


_OWNED: dict[type, type] = {}


def _owned(cls: type) -> type:
    """A subclass whose ``__del__`` does nothing: the renderer frees the context itself, in order, and OSMesa's
    ``free`` fails when called a second time at interpreter exit."""
    if cls not in _OWNED:
        _OWNED[cls] = type(f"Owned{cls.__name__}", (cls,), {"__del__": lambda self: None})
    return _OWNED[cls]


def require_backend() -> str:
    """The backend in use; raises RenderBackendError with install advice when none works."""
    if _failure is not None:
        raise RenderBackendError(
            "no offscreen OpenGL backend works (" + _failure + "). Install EGL ("
            + _PACKAGES["egl"] + ") or OSMesa (" + _PACKAGES["osmesa"] + "), e.g. `apt-get install libosmesa6`, "
            "or set MUJOCO_GL to a working backend")
    return os.environ.get("MUJOCO_GL", "")


def renderer_info() -> dict[str, str]:
    """The backend and the GL vendor / renderer / version strings of an offscreen context (for benchmark
    records: "llvmpipe" is Mesa's CPU rasteriser, a GPU names itself)."""
    cls = context_class()
    ctx = cls(8, 8)
    ctx.make_current()
    try:
        from OpenGL import GL

        info = {k: GL.glGetString(v).decode(errors="replace")
                for k, v in (("vendor", GL.GL_VENDOR), ("renderer", GL.GL_RENDERER), ("version", GL.GL_VERSION))}
    finally:
        ctx.free()
    return {"backend": os.environ.get("MUJOCO_GL", ""), **info}
