"""The environment variables hitmem reads, checked in one place before any work (``hitmem`` calls
:func:`check_environment` first, before anything imports MuJoCo).

- ``MUJOCO_GL``: unset (hitmem chooses EGL, then OSMesa) or a backend MuJoCo can render offscreen with on this
  system. MuJoCo itself raises at import on other values, from whichever module imports it first.
- ``HITMEM_CACHE_DIR``: ``off`` / ``none``, or a folder (made if missing) that takes writes.
- ``HITMEM_CACHE_MAX_GB``: a number of gigabytes, at least 0.
- ``HITMEM_SCENE_PATH``: folders of users' own scenes (``os.pathsep``-separated; ``hitmem --scenes DIR`` sets
  it), each an existing folder.
- ``HITMEM_LLM_BASE_URL`` (else ``OPENAI_BASE_URL``): an http(s) URL when set. ``HITMEM_LLM_MODEL`` is checked
  where the LLM planner is asked for (``--planner llm``), as the planner needs both.

Each bad value is one ``HitmemError`` line naming the variable, its value and what it accepts.
"""

from __future__ import annotations

import math
import os
import sys
import urllib.parse
from pathlib import Path

from .errors import HitmemError

# MuJoCo's names (mujoco/rendering/classic/gl_context.py) that make an offscreen context; its others (disable, ...)
# turn rendering off, which nothing here can work with
CACHE_ENV, CACHE_OFF = "HITMEM_CACHE_DIR", ("off", "none")
GL_BACKENDS = {"linux": ("egl", "osmesa", "glfw", "glx"), "win32": ("glfw", "wgl"), "darwin": ("glfw", "cgl")}


def gl_backends() -> tuple[str, ...]:
    return GL_BACKENDS.get(sys.platform, ("glfw",))


def check_mujoco_gl() -> None:
    value = os.environ.get("MUJOCO_GL")
    if value is None or not value.strip():
        return
    if value.strip().lower() not in gl_backends():
        raise HitmemError(f"MUJOCO_GL: '{value}' is not an offscreen rendering backend ({', '.join(gl_backends())}; "
                          "unset it to let hitmem choose)")


def check_cache_max_gb() -> float:
    text = os.environ.get("HITMEM_CACHE_MAX_GB", "4")
    try:
        gb = float(text)
    except ValueError:
        gb = math.nan
    if not math.isfinite(gb) or gb < 0:
        raise HitmemError(f"HITMEM_CACHE_MAX_GB: '{text}' is not a number of gigabytes (0 or more)")
    return gb


def check_llm_url() -> None:
    for var in ("HITMEM_LLM_BASE_URL", "OPENAI_BASE_URL"):
        value = os.environ.get(var, "").strip()
        if value:
            parsed = urllib.parse.urlparse(value)
            if parsed.scheme not in ("http", "https") or not parsed.netloc:
                raise HitmemError(f"{var}: '{value}' is not an http(s) URL (e.g. http://localhost:8000/v1)")
            return  # the first one set is the one used


SCENE_PATH_ENV = "HITMEM_SCENE_PATH"


def scene_path() -> list[Path]:
    """The folders ``HITMEM_SCENE_PATH`` names (``os.pathsep``-separated; ``hitmem --scenes DIR`` adds to it): where
    users keep their own scenes, searched after the shipped ``scenes/``."""
    return [Path(v).expanduser() for v in os.environ.get(SCENE_PATH_ENV, "").split(os.pathsep) if v.strip()]


def add_scene_path(folders: list[Path], what: str = "--scenes") -> None:
    """Append ``folders`` (absolute) to ``HITMEM_SCENE_PATH``, so pool and Ray workers inherit them, and check it."""
    os.environ[SCENE_PATH_ENV] = os.pathsep.join(str(p) for p in [*scene_path(), *(f.absolute() for f in folders)])
    check_scene_path(what)


def check_scene_path(what: str = SCENE_PATH_ENV) -> None:
    """Every folder of ``HITMEM_SCENE_PATH`` exists and is a folder; ``what`` names it in the error."""
    for folder in scene_path():
        if not folder.is_dir():
            why = "is a file" if folder.exists() else "does not exist"
            raise HitmemError(f"{what}: '{folder}' {why}; it names folders of scene YAML files")


def check_cache_dir(what: str = CACHE_ENV) -> None:
    """``HITMEM_CACHE_DIR`` (when set and not off) is a folder that takes writes, or can be made one; ``what``
    names it in the error (``--cache-dir`` when the flag set it)."""
    from .outputs import check_out_dir

    value = os.environ.get(CACHE_ENV, "").strip()
    if value and value.lower() not in CACHE_OFF:
        check_out_dir(value, what)


def check_environment() -> None:
    """Every variable above but the cache folder (checked by the commands that use it)."""
    check_mujoco_gl()
    check_cache_max_gb()
    check_scene_path()
    check_llm_url()


__all__ = ["check_environment", "check_cache_dir", "check_scene_path", "scene_path", "add_scene_path",
           "check_mujoco_gl", "check_cache_max_gb", "gl_backends"]
