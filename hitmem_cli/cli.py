"""The ``hitmem`` command line. Parses, calls one function per command, prints; heavy imports stay inside commands.

Bad input (an unknown scene, a malformed file, an impossible pose) prints one line ``error: <file>: <field>: ...``
to stderr and exits with code 2, never a traceback.
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict
from pathlib import Path
from typing import Annotated

import typer

app = typer.Typer(help="HitMem: memory in changing homes, on MuJoCo (Dyna-THOR re-created).", no_args_is_help=True,
                  add_completion=False, pretty_exceptions_enable=False)
scenes_app = typer.Typer(help="List, render and export household scenes.", no_args_is_help=True)
app.add_typer(scenes_app, name="scenes")

SceneArg = Annotated[str, typer.Argument(help="scene name (e.g. kitchen_1) or path to a scene YAML")]
OutDir = Annotated[Path, typer.Option("--out", help="output folder")]


@scenes_app.command("list")
def scenes_list(as_json: Annotated[bool, typer.Option("--json", help="print JSON lines")] = False):
    """Name, category, rooms, carriers and objects of every scene."""
    from .scenes_cmd import list_scenes

    rows = list_scenes()
    if as_json:
        for r in rows:
            typer.echo(json.dumps(asdict(r)))
        return
    typer.echo(f"{'scene':<16}{'category':<13}{'rooms':>6}{'carriers':>10}{'objects':>9}")
    for r in rows:
        typer.echo(f"{r.name:<16}{r.category:<13}{r.rooms:>6}{r.carriers:>10}{r.objects:>9}")


@scenes_app.command("render")
def scenes_render(scene: SceneArg, out: OutDir,
                  pose: Annotated[str | None, typer.Option(help="ego pose X,Y,HEADING[,HORIZON] (m, deg)")] = None,
                  shadows: Annotated[bool, typer.Option(help="cast shadows (slow on a CPU)")] = False,
                  size: Annotated[int, typer.Option(help="image width and height, pixels")] = 400):
    """Render the ego view: OUT/rgb.png, OUT/depth.png (colour-mapped), OUT/seg.png."""
    from .scenes_cmd import parse_pose, render_scene

    paths = render_scene(scene, out, parse_pose(pose), shadows=shadows, width=size, height=size)
    for p in paths.values():
        typer.echo(str(p))


@scenes_app.command("export")
def scenes_export(scene: SceneArg, out: Annotated[Path, typer.Option("--out", help="MJCF file to write")]):
    """Write the scene as plain MJCF that mujoco.MjModel.from_xml_path and the MuJoCo viewer open."""
    from .scenes_cmd import export_scene

    typer.echo(str(export_scene(scene, out)))


@app.command("validate")
def validate(paths: Annotated[list[Path], typer.Argument(help="scene YAML files or folders")]):
    """Check scene files: schema, names, categories, geometry, reachability."""
    from .scenes_cmd import validate as run

    bad = run(paths)
    for _, msg in bad:
        typer.echo(f"error: {msg}", err=True)
    if bad:
        raise typer.Exit(2)
    typer.echo("all files valid")


@app.command("demo")
def demo(out: Annotated[Path, typer.Option("--out", help="output folder")] = Path("demo"),
         scene: Annotated[str, typer.Option(help="scene to use")] = "kitchen_1"):
    """A short ground-truth pick-and-place: prints each action and writes the frames to OUT."""
    from .scenes_cmd import demo as run

    for line in run(out, scene):
        typer.echo(line)
    typer.echo(f"frames in {out}/")


def main(argv: list[str] | None = None) -> None:
    """Console entry point: user errors become one line and exit code 2."""
    from .errors import HitmemError

    try:
        app(args=argv, standalone_mode=True)
    except HitmemError as e:
        typer.echo(f"error: {e}", err=True)
        sys.exit(2)


if __name__ == "__main__":
    main()
