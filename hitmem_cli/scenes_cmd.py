"""What the ``hitmem scenes ...``, ``hitmem validate`` and ``hitmem demo`` commands do (cli.py only parses)."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

from .errors import HitmemError
from .images import colorize_depth, colorize_labels, save_png


class UserError(HitmemError):
    """Bad input from the command line: printed as one line, exit code 2."""


@dataclass(frozen=True)
class SceneSummary:
    name: str
    category: str
    rooms: int
    carriers: int
    objects: int
    path: str


def list_scenes() -> list[SceneSummary]:
    """Every scene under scenes/, from the files alone (no compiling)."""
    from .sim.spec import load_scene_file, scene_files
    from .vocabulary import CATEGORIES

    out = []
    for name, path in scene_files().items():
        s = load_scene_file(path)
        carriers = sum(CATEGORIES[f.category].role == "carrier" for f in s.furniture)
        out.append(SceneSummary(name, s.category, len(s.rooms), carriers, len(s.objects), str(path)))
    return out


def parse_pose(text: str | None) -> tuple[float, ...] | None:
    """'X,Y,HEADING[,HORIZON]' -> floats; None passes through."""
    if text is None:
        return None
    try:
        vals = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise UserError(f"--pose: '{text}' must be X,Y,HEADING[,HORIZON] numbers") from None
    if not all(math.isfinite(v) for v in vals):
        raise UserError(f"--pose: '{text}' must be finite numbers")
    if len(vals) not in (3, 4):
        raise UserError(f"--pose: '{text}' must have 3 or 4 comma-separated numbers")
    if vals[2] % 90:
        raise UserError(f"--pose: heading {vals[2]:g} must be a multiple of 90")
    return vals


def render_scene(scene: str, out: Path, pose: tuple[float, ...] | None = None, *, shadows: bool = False,
                 width: int = 400, height: int = 400) -> dict[str, Path]:
    """Write rgb.png, depth.png (colour-mapped) and seg.png of the ego view; returns the paths."""
    from .sim.env import DynaEnv

    with DynaEnv(scene, width=width, height=height, shadows=shadows) as env:
        try:
            obs, _ = env.reset(options={"ego_pose": pose} if pose else None)
        except ValueError as e:
            raise UserError(f"--pose: {e}") from None
        out = Path(out)
        return {
            "rgb": save_png(out / "rgb.png", obs.rgb),
            "depth": save_png(out / "depth.png", colorize_depth(obs.depth)),
            "seg": save_png(out / "seg.png", colorize_labels(obs.seg)),
        }


def export_scene(scene: str, out: Path) -> Path:
    """Write the composed scene as MJCF that MuJoCo's own loader and viewer open: ``out`` (an ``.xml`` file) and
    its meshes in ``<stem>_assets/`` beside it (the model's ``compiler assetdir``). Checked by loading it before
    anything at ``out`` is replaced."""
    import shutil
    import tempfile

    import mujoco

    from .sim.scene import load_scene

    out = Path(out)
    if out.suffix.lower() != ".xml":
        raise UserError(f"--out: {out}: an MJCF file's name ends in .xml")
    root = load_scene(scene, keep_mjcf=True).mjcf_model
    folder = f"{out.stem}_assets"
    # dm_control writes asset files by their names in its virtual file system and no asset folder: add one
    xml = root.to_xml_string().replace("<compiler ", f'<compiler assetdir="{folder}" ', 1)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.stem}."))
    try:
        (tmp / folder).mkdir()
        for name, data in root.get_assets().items():
            (tmp / folder / name).write_bytes(data)
        (tmp / out.name).write_text(xml)
        mujoco.MjModel.from_xml_path(str(tmp / out.name))
        shutil.rmtree(out.parent / folder, ignore_errors=True)
        os.replace(tmp / folder, out.parent / folder)
        os.replace(tmp / out.name, out)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return out


def validate(paths: list[Path], progress=None, warn=None, strict: bool = False) -> tuple[list[tuple[Path, str]], int]:
    """Check scene and task files (and folders of them); returns (path, error) per bad file and the file count.
    Openables that do not open free or whose inside is out of reach (``sim.scene.openable_problems``) go to
    ``warn`` as "PATH: furniture ID: ..." lines, or are errors with ``strict`` (the first one per file).

    Files whose names start with '_' are include fragments, checked through the tasks that include them."""
    from .sim.scene import build_scene, openable_problems
    from .sim.spec import load_scene_file
    from .tasks_cmd import check_task_file, is_task_file

    files: list[Path] = []
    for p in paths:
        p = Path(p)
        if p.is_dir():
            files += sorted(f for f in p.rglob("*.yaml") if not f.name.startswith("_"))
        elif p.exists():
            files.append(p)
        else:
            raise UserError(f"{p}: no such file or folder")
    if not files:
        raise UserError("validate: no YAML files found in " + ", ".join(map(str, paths)))
    bad = []
    envs: dict = {}
    tasks = [f for f in files if is_task_file(f)]
    for f in files:
        try:
            if f in tasks:
                check_task_file(f, envs)
            else:
                problems = [f"{f}: furniture {p}" for p in openable_problems(build_scene(load_scene_file(f)))]
                if problems and strict:
                    raise UserError(problems[0])
                for line in problems:
                    (warn or print)(line)
        except HitmemError as e:
            bad.append((f, str(e)))
    for env in envs.values():
        env.close()
    if progress and tasks:
        progress(f"checked {len(files) - len(tasks)} scene files and {len(tasks)} task files")
    return bad, len(files)


def demo(out: Path, scene: str = "kitchen_1") -> list[str]:
    """A short ground-truth pick-and-place in ``scene``: renders views and returns a log of what happened."""
    import numpy as np

    from .sim.actions import Action
    from .sim.env import DynaEnv
    from .vocabulary import can_place

    out = Path(out)
    lines = []
    with DynaEnv(scene) as env:
        obs, _ = env.reset()
        save_png(out / "start_rgb.png", obs.rgb)
        world = env.world
        cat = env.scene.catalog
        # the first carried object on an open surface, and another receptacle that accepts it
        obj = next(o for o in sorted(env.scene.parents) if world.enclosing_closed(o) is None
                   and cat[env.scene.parents[o]].role == "carrier")
        dest = next(e.id for e in cat.of_role("carrier") if e.id != env.scene.parents[obj]
                    and can_place(cat[obj].category, e.category) and not e.info.openable)
        plan = [Action("GoToObject", object_id=obj), Action("PickupObject", object_id=obj),
                Action("GoToObject", object_id=dest), Action("PutObject", object_id=dest)]
        for k, act in enumerate(plan):
            obs, _, _, _, info = env.step(act, privileged=True)
            lines.append(f"{act.name:<13} {act.object_id:<16} ok={info['success']!s:<5} steps={info['steps']:<3}"
                         f" {info['reason']}")
            save_png(out / f"step{k}_{act.name}.png", obs.rgb)
        where = world.support_of(obj)
        lines.append(f"{obj} now rests on {where[0] if where else 'nothing'}; ego steps {env.log.ego_steps}")
        save_png(out / "end_depth.png", colorize_depth(obs.depth))
        save_png(out / "end_seg.png", colorize_labels(np.asarray(obs.seg)))
    return lines
