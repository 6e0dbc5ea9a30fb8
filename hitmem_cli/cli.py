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
scenes_app = typer.Typer(help="List, render, export and generate household scenes.", no_args_is_help=True)
app.add_typer(scenes_app, name="scenes")
tasks_app = typer.Typer(help="List, show and compose Dyna task files.", no_args_is_help=True)
app.add_typer(tasks_app, name="tasks")
cache_app = typer.Typer(help="The on-disk cache of pre-explorations (HITMEM_CACHE_DIR).", no_args_is_help=True)
app.add_typer(cache_app, name="cache")

SceneArg = Annotated[str, typer.Argument(help="scene name (e.g. kitchen_1) or path to a scene YAML")]
OutDir = Annotated[Path, typer.Option("--out", help="output folder")]
RUN_DIR = Path("runs/latest")
Workers = Annotated[int, typer.Option(min=0, show_default=False,
                                      help="episodes in parallel; default: the core count (at most 8)")]
ExecutorName = Annotated[str, typer.Option("--executor", help="auto (serial for one worker, else pool), serial, "
                                                              "pool (local processes) or ray")]
RayAddress = Annotated[str | None, typer.Option(help="Ray cluster address, with --executor ray (default: a local "
                                                     "Ray for the run)")]
CacheDir = Annotated[Path | None, typer.Option("--cache-dir", help="pre-exploration cache folder (default: "
                                               "HITMEM_CACHE_DIR, else ~/.cache/hitmem)")]
NoCache = Annotated[bool, typer.Option("--no-cache", help="do not read or write the on-disk exploration cache")]


def _echo_json_lines(rows) -> None:
    """One JSON object per line for dataclass rows (the --json form of the list commands)."""
    for r in rows:
        typer.echo(json.dumps(asdict(r)))


@scenes_app.command("list")
def scenes_list(as_json: Annotated[bool, typer.Option("--json", help="print JSON lines")] = False):
    """Name, category, rooms, carriers and objects of every scene."""
    from .scenes_cmd import list_scenes

    rows = list_scenes()
    if as_json:
        _echo_json_lines(rows)
        return
    w = max([len("scene"), *(len(r.name) for r in rows)]) + 2  # generated scenes have long names
    typer.echo(f"{'scene':<{w}}{'category':<13}{'rooms':>6}{'carriers':>10}{'objects':>9}")
    for r in rows:
        typer.echo(f"{r.name:<{w}}{r.category:<13}{r.rooms:>6}{r.carriers:>10}{r.objects:>9}")


@scenes_app.command("render")
def scenes_render(scene: SceneArg, out: OutDir,
                  pose: Annotated[str | None, typer.Option(help="ego pose X,Y,HEADING[,HORIZON] (m, deg)")] = None,
                  shadows: Annotated[bool, typer.Option(help="cast shadows (slow on a CPU)")] = False,
                  size: Annotated[int, typer.Option(min=1, max=400, help="image width and height, pixels (at most "
                                                    "400: the compiled scene's offscreen buffer)")] = 400):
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


@scenes_app.command("generate")
def scenes_generate(category: Annotated[str, typer.Argument(help="kitchen, living_room, bedroom or bathroom")],
                    seed: Annotated[int, typer.Option(min=0, help="layout seed: same seed, same scene")],
                    out: Annotated[Path, typer.Option("--out", help="scene YAML to write; its name is the file's")]):
    """Write a procedurally generated room scene (unseen layouts for the generalization suite)."""
    from .sim.generate import write_scene

    typer.echo(str(write_scene(category, seed, out)))


@app.command("validate")
def validate(paths: Annotated[list[Path], typer.Argument(help="scene or task YAML files, or folders of them")]):
    """Check scene files (schema, geometry, reachability) and task files (schema, ids, the expert reaches the goal)."""
    from .scenes_cmd import validate as run

    bad, n = run(paths, progress=lambda msg: typer.echo(msg, err=True))
    for _, msg in bad:
        typer.echo(f"error: {msg}", err=True)
    if bad:
        raise typer.Exit(2)
    typer.echo(f"all {n} files valid")


@tasks_app.command("list")
def tasks_list(selector: Annotated[str, typer.Argument(help="dyna, smoke, houses, all, a glob or ids")] = "dyna",
               as_json: Annotated[bool, typer.Option("--json", help="print JSON lines")] = False):
    """Id, scene, category, sub-goals, displacements and expert steps of every task."""
    from .tasks_cmd import list_tasks

    rows = list_tasks(selector)
    if as_json:
        _echo_json_lines(rows)
        return
    typer.echo(f"{'task':<24}{'scene':<16}{'subgoals':>9}{'expert':>8}  displacements")
    for r in rows:
        disp = ", ".join(f"{k}@{t}" for k, t in zip(r.displacements, r.triggers, strict=True))
        typer.echo(f"{r.id:<24}{r.scene:<16}{r.subgoals:>9}{r.expert_steps or '-':>8}  {disp}")
    typer.echo(f"{len(rows)} tasks over {len({r.scene for r in rows})} scenes")


@tasks_app.command("show")
def tasks_show(task: Annotated[str, typer.Argument(help="task id")]):
    """The task with its includes merged."""
    from .tasks_cmd import show_task

    typer.echo(show_task(task), nl=False)


@tasks_app.command("schema")
def tasks_schema():
    """The task file format as JSON Schema."""
    from .bench.spec import json_schema

    typer.echo(json_schema())


@tasks_app.command("compose")
def tasks_compose(paths: Annotated[list[Path], typer.Argument(help="task files to fill in")]):
    """Write the expert demonstration (and expert_steps) into task files by acting them out with ground truth."""
    from .tasks_cmd import compose

    for line in compose(paths):
        typer.echo(line)


@app.command("run")
def run(method: Annotated[str, typer.Option(help="expert, hitmem, delta, conceptgraphs, dovsg, dynamem, all (the "
                                                 "five memory methods, each in OUT/<method>), or package.module:Class")]
        = "expert",
        tasks: Annotated[str, typer.Option(help="dyna, smoke, houses, a glob, a file, or ids a,b")] = "smoke",
        out: Annotated[Path, typer.Option(help="run folder: episodes.jsonl, summary.csv, table.md")] = RUN_DIR,
        seeds: Annotated[int, typer.Option(min=1, help="seeds per task")] = 1,
        instructions: Annotated[str, typer.Option(help="clear, medium, vague, a list, or all")] = "clear",
        overwrite: Annotated[bool, typer.Option(help="replace an existing episodes.jsonl")] = False,
        resume: Annotated[bool, typer.Option(help="keep the episodes already in OUT, run the rest")] = False,
        workers: Workers = 0, executor: ExecutorName = "auto", address: RayAddress = None,
        planner: Annotated[str, typer.Option(help="instruction planner: rule, llm or oracle")] = "rule",
        noise: Annotated[str, typer.Option(help="perception noise: default or none")] = "default",
        set_: Annotated[list[str] | None, typer.Option("--set", help="method parameter key=value (repeatable)")]
        = None, cache_dir: CacheDir = None, no_cache: NoCache = False,
        record: Annotated[bool, typer.Option(help="record every episode: OUT/videos/*.gif, OUT/traces/*.json")]
        = False):
    """Run a method on tasks; prints one line per episode and the SR / SPL / GCR table."""
    from .agent import noise_config
    from .agent.cache import set_cache_dir
    from .bench.executors import make_executor
    from .bench.runner import check_method_options, load_tasks, parse_levels, parse_sets
    from .bench.runner import run as run_all
    from .planning import PLANNERS
    from .registry import MEMORY_METHODS

    set_cache_dir(cache_dir, no_cache)  # before any episode: pool workers inherit the environment
    methods = list(MEMORY_METHODS) if method == "all" else [method]
    PLANNERS.get(planner)
    noise_config(noise, {})  # an unknown --noise fails here, not in every episode
    levels = parse_levels(instructions)
    options = {"planner": planner, "noise": noise, "params": parse_sets(set_ or [])}
    make_executor(executor, workers, address)  # unknown executor, --address without ray, no Ray: fail first
    for m in methods:  # unknown method, planner or parameter: fail before loading anything
        check_method_options(m, options)
    selected = load_tasks(tasks)
    failed = 0
    for m in methods:
        folder = out / m if method == "all" else out
        if len(methods) > 1:
            typer.echo(f"--- {m} -> {folder}")
        rows, table = run_all(m, selected, folder, seeds=seeds, levels=levels, overwrite=overwrite, resume=resume,
                              workers=workers, executor=executor, address=address, progress=typer.echo,
                              options=options, record=folder if record else None)
        typer.echo("")
        typer.echo(table, nl=False)
        errors = sum(bool(r["error"]) for r in rows)
        failed += errors
        typer.echo(f"{len(rows)} episodes, {errors} errors -> {folder}/episodes.jsonl, summary.csv, table.md")
    if failed:
        raise typer.Exit(1)


@app.command("replay")
def replay(run_dir: Annotated[Path, typer.Argument(help="a run folder (config.json, episodes.jsonl)")],
           task: Annotated[str, typer.Argument(help="task id of one of its episodes")],
           seed: Annotated[int, typer.Option(help="the episode's seed")] = 0,
           level: Annotated[str, typer.Option(help="the episode's instruction level")] = "clear",
           out: Annotated[Path | None, typer.Option(help="folder for videos/ and traces/ (default: RUN_DIR)")]
           = None):
    """Re-run one episode of a finished run with recording on; says whether it reproduces the stored row."""
    from .inspect.replay import replay as run_replay

    report = run_replay(run_dir, task, seed=seed, level=level, out=out)
    for line in report.lines():
        typer.echo(line)
    if not report.matches:
        raise typer.Exit(1)


@app.command("ablate")
def ablate(suite: Annotated[str, typer.Argument(help="components, tracking, decay-scale, descriptions, or a YAML")],
           tasks: Annotated[str | None, typer.Option(help="replace the suite's task selector")] = None,
           seeds: Annotated[int, typer.Option(min=1, help="seeds per task")] = 1,
           out: Annotated[Path, typer.Option(help="OUT/<suite>/<variant>/ run folders")] = Path("runs/ablate"),
           workers: Workers = 0, executor: ExecutorName = "auto", address: RayAddress = None,
           resume: Annotated[bool, typer.Option(help="keep finished episodes, run the rest")] = False,
           overwrite: Annotated[bool, typer.Option(help="replace existing variant runs")] = False,
           cache_dir: CacheDir = None, no_cache: NoCache = False):
    """Run an ablation suite (variants of a method as config overrides) and print its table."""
    from .agent.cache import set_cache_dir
    from .bench.executors import make_executor
    from .bench.suites import load_suite, run_suite

    set_cache_dir(cache_dir, no_cache)
    make_executor(executor, workers, address)
    table = run_suite(load_suite(suite), out, tasks=tasks, seeds=seeds, workers=workers, executor=executor,
                      address=address, resume=resume, overwrite=overwrite, progress=typer.echo)
    typer.echo("")
    typer.echo(table, nl=False)


def _cache_folder(cache_dir: Path | None) -> Path | None:
    """The on-disk cache folder (after ``--cache-dir``); None, said aloud, when it is off."""
    from .agent.cache import cache_dir as folder_now
    from .agent.cache import set_cache_dir

    set_cache_dir(cache_dir)
    folder = folder_now()
    if folder is None:
        typer.echo("the on-disk exploration cache is off (HITMEM_CACHE_DIR=off)")
    return folder


@cache_app.command("info")
def cache_info(cache_dir: CacheDir = None):
    """Print the cache folder, its entry count and size."""
    from .agent.cache import entries

    folder = _cache_folder(cache_dir)
    if folder is not None:
        files = entries(folder)
        typer.echo(f"{folder}: {len(files)} entries, {sum(f.stat().st_size for f in files) / 1e6:.1f} MB")


@cache_app.command("clear")
def cache_clear(cache_dir: CacheDir = None):
    """Remove every entry of the cache folder."""
    from .agent.cache import clear

    folder = _cache_folder(cache_dir)
    if folder is not None:
        typer.echo(f"removed {clear(folder)} entries from {folder}")


@app.command("report")
def report_cmd(dirs: Annotated[list[Path], typer.Argument(help="run or suite folders (searched recursively)")],
               out: Annotated[Path, typer.Option(help="folder for the tables and figures")] = Path("runs/report"),
               fmt: Annotated[str, typer.Option("--format", help="comma list of md, csv, tex")] = "md,csv,tex"):
    """Rebuild the paper's tables (Table 2, the suites) and figures from episodes.jsonl files alone."""
    from .report import report

    for p in report(dirs, out, formats=tuple(f.strip() for f in fmt.split(",") if f.strip())):
        typer.echo(str(p))


@app.command("plan")
def plan(instruction: Annotated[str, typer.Argument(help="the instruction, quoted")],
         planner: Annotated[str, typer.Option(help="rule, llm or oracle")] = "rule",
         task: Annotated[str | None, typer.Option(help="task id (the oracle needs one)")] = None,
         as_json: Annotated[bool, typer.Option("--json", help="print JSON")] = False):
    """Turn an instruction into sub-goals (after the plan checker's repairs)."""
    from .plan_cmd import plan_text

    r = plan_text(instruction, planner, task=task)
    if as_json:
        typer.echo(json.dumps(r))
        return
    for d, h in zip(r["described"], r["hints"], strict=True):
        typer.echo(d + (f"   ({', '.join(f'{k}: {v}' for k, v in h.items())})" if h else ""))
    for rep in r["repairs"]:
        typer.echo(f"repair: {rep}")
    if r["error"]:
        typer.echo(f"error: {r['error']}", err=True)
        raise typer.Exit(2)


@app.command("plan-accuracy")
def plan_accuracy(tasks: Annotated[str, typer.Option(help="dyna, smoke, houses, all, ids, a glob")] = "dyna",
                  planner: Annotated[str, typer.Option(help="rule, llm or oracle")] = "rule",
                  as_json: Annotated[bool, typer.Option("--json", help="print JSON (with the misses)")] = False):
    """A planner's accuracy against the gold sub-goals, per wording level (exact plans and sub-goal LCS)."""
    from .plan_cmd import accuracy_lines, parse_accuracy_report

    r = parse_accuracy_report(tasks, planner)
    if as_json:
        typer.echo(json.dumps(r))
        return
    for line in accuracy_lines(r):
        typer.echo(line)
    for lv, s in r["levels"].items():
        for m in s["misses"]:
            typer.echo(f"miss [{lv}] {m['task']}: {m['instruction']!r} -> {m['predicted']} (gold {m['gold']})")


@app.command("demo")
def demo(out: Annotated[Path, typer.Option("--out", help="output folder")] = Path("demo"),
         scene: Annotated[str, typer.Option(help="scene to use")] = "kitchen_1"):
    """A short ground-truth pick-and-place: prints each action and writes the frames to OUT."""
    from .scenes_cmd import demo as run

    for line in run(out, scene):
        typer.echo(line)
    typer.echo(f"frames in {out}/")


@app.command("explore")
def explore(scene: SceneArg,
            noise: Annotated[str, typer.Option(help="perception noise: none or default")] = "default",
            out: Annotated[Path | None, typer.Option(help="folder for map.png")] = None,
            seed: Annotated[int, typer.Option(help="perception noise seed")] = 0,
            as_json: Annotated[bool, typer.Option("--json", help="print the report as JSON")] = False):
    """Pre-explore a scene, build HitMem's memory from the frames, report its quality against ground truth."""
    from .explore_cmd import explore as run_explore

    report = run_explore(scene, noise=noise, out=out, seed=seed)
    if as_json:
        typer.echo(json.dumps(report))
        return
    for k, v in report.items():
        typer.echo(f"{k:<24}{v}")


def main(argv: list[str] | None = None) -> None:
    """Console entry point: user errors become one line and exit code 2. The native libraries run one thread
    each here too, as in pool workers (``worker_init``; an OMP_NUM_THREADS etc. set by the user wins)."""
    from .bench.executors import worker_init
    from .errors import HitmemError

    worker_init()

    try:
        app(args=argv, standalone_mode=True)
    except HitmemError as e:
        from .yamlio import one_line

        typer.echo(f"error: {one_line(e)}", err=True)  # a flag's value may hold a line break
        sys.exit(2)


if __name__ == "__main__":
    main()
