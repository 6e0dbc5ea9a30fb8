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

@app.callback()
def _root(scenes: Annotated[list[Path] | None, typer.Option(
        "--scenes", help="a folder of your own scene YAML files, searched after the shipped ones (repeatable; "
                         "adds to HITMEM_SCENE_PATH)")] = None):
    """HitMem: memory in changing homes, on MuJoCo (Dyna-THOR re-created)."""
    if scenes:
        from .environment import add_scene_path

        add_scene_path(scenes)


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
LLMCache = Annotated[Path | None, typer.Option("--llm-cache", help="the LLM planner's recording: answers found in "
                                               "FILE are replayed offline, new ones asked and added (default: "
                                               "HITMEM_LLM_CACHE)")]


def _llm_cache(path: Path | None) -> None:
    if path is not None:
        from .planning.llm import set_llm_cache

        set_llm_cache(path)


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
    from .outputs import check_out_dir
    from .scenes_cmd import parse_pose, render_scene

    check_out_dir(out)
    paths = render_scene(scene, out, parse_pose(pose), shadows=shadows, width=size, height=size)
    for p in paths.values():
        typer.echo(str(p))


@scenes_app.command("export")
def scenes_export(scene: SceneArg, out: Annotated[Path, typer.Option("--out", help="MJCF file to write")]):
    """Write the scene as plain MJCF that mujoco.MjModel.from_xml_path and the MuJoCo viewer open."""
    from .outputs import check_out_file
    from .scenes_cmd import export_scene

    check_out_file(out)
    typer.echo(str(export_scene(scene, out)))


@scenes_app.command("generate")
def scenes_generate(category: Annotated[str, typer.Argument(help="kitchen, living_room, bedroom, bathroom, or house "
                                                                 "(with --rooms)")],
                    seed: Annotated[int, typer.Option(min=0, help="layout seed: same seed, same scene")],
                    out: Annotated[Path, typer.Option("--out", help="scene YAML to write; its name is the file's")],
                    size: Annotated[str, typer.Option(help="W,D: the room's width and depth in metres (multiples of "
                                                           "0.25, 2.5-8); default: drawn from the seed")] = "",
                    rooms: Annotated[int | None, typer.Option(help="a house's number of rooms, 2-8 (living room, "
                                                                   "kitchen, bedrooms, bathrooms)")] = None):
    """Write a procedurally generated room or house scene (unseen layouts for the generalization suite; houses of
    2-8 rooms for the scalability study)."""
    from .outputs import check_out_file
    from .sim.spec import ROOM_TYPES, SceneError
    from .vocabulary import suggest

    check_out_file(out)
    kinds = (*ROOM_TYPES, "house")
    if category not in kinds:
        raise SceneError(f"scenes generate: category: unknown '{category}'.{suggest(category, kinds)} One of: "
                         f"{', '.join(kinds)}")
    if category == "house":
        from .sim.house import write_house

        if rooms is None:
            raise SceneError("scenes generate house: --rooms: required (2 to 8)")
        if size:
            raise SceneError("scenes generate house: --size: a house's room sizes are drawn from the seed")
        typer.echo(str(write_house(rooms, seed, out)))
        return
    if rooms is not None:
        raise SceneError(f"scenes generate {category}: --rooms: only for a house (hitmem scenes generate house ...)")
    from .sim.generate import write_scene

    dims = None
    if size:
        try:
            dims = tuple(float(v) for v in size.split(","))
        except ValueError:
            raise SceneError(f"scenes generate: --size: width,depth in metres, got '{size}'") from None
    typer.echo(str(write_scene(category, seed, out, size=dims)))


@app.command("validate")
def validate(paths: Annotated[list[Path], typer.Argument(help="scene or task YAML files, or folders of them")],
             strict: Annotated[bool, typer.Option(help="openables that hit something when open, or whose inside "
                                                       "is out of reach, are errors (else warnings)")] = False):
    """Check scene files (schema, geometry, reachability, openables) and task files (schema, ids, the expert
    reaches the goal)."""
    from .scenes_cmd import validate as run

    bad, n = run(paths, progress=lambda msg: typer.echo(msg, err=True),
                 warn=lambda msg: typer.echo(f"warning: {msg}", err=True), strict=strict)
    for _, msg in bad:
        typer.echo(f"error: {msg}", err=True)
    if bad:
        raise typer.Exit(2)
    typer.echo(f"all {n} files valid")


@tasks_app.command("list")
def tasks_list(selector: Annotated[str, typer.Argument(help="dyna (dyna-v1: the frozen v1 set), smoke, houses, "
                                                             "all, a glob or ids")] = "dyna",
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
    from .outputs import check_out_file
    from .tasks_cmd import compose

    for p in paths:
        if p.exists():
            check_out_file(p, "tasks compose")
    for line in compose(paths):
        typer.echo(line)


@tasks_app.command("draft")
def tasks_draft(scene: SceneArg,
                out: Annotated[Path, typer.Option(help="folder: the tasks go to OUT/<scene>/")] = Path("tasks-draft"),
                seed: Annotated[int, typer.Option(min=0, help="drafting seed (same seed, same files)")] = 0,
                n: Annotated[int, typer.Option("--n", min=1, max=20, help="tasks to draft")] = 5,
                version: Annotated[int, typer.Option(help="benchmark_version: 3 (Dyna v2's properties), 5 (v2's "
                                                          "with step budgets scaled with the house and every "
                                                          "kind across houses: the house set), 4 (its first "
                                                          "draft) or 1 (drafted as v1 was)")] = 3):
    """Draft a Dyna task set for a scene (yours too: --scenes DIR): patterns of 3-5 sub-goals, the human's
    displacements, the expert; each task composed, replayed and checked. Then run `hitmem tasks probe` on them."""
    from .bench.draft import draft_scene
    from .outputs import check_out_dir

    check_out_dir(out)
    paths = draft_scene(scene, out, seed=seed, n=n, version=version, progress=lambda m: typer.echo(m, err=True))
    typer.echo(f"{len(paths)} tasks in {paths[0].parent}; next: hitmem tasks probe {paths[0].parent}")


@tasks_app.command("probe")
def tasks_probe(selector: Annotated[str, typer.Argument(help="dyna, smoke, houses, a glob, a file, or ids a,b")]
                = "dyna",
                out: Annotated[Path, typer.Option(help="folder: one run folder per probe")] = Path("runs/probe"),
                seeds: Annotated[int, typer.Option(min=1, help="seeds per task")] = 1,
                resume: Annotated[bool, typer.Option(help="keep the probes' episodes already in OUT")] = False,
                overwrite: Annotated[bool, typer.Option(help="replace the probes' episodes in OUT")] = False,
                noise: Annotated[str, typer.Option(help="perception noise: default or none")] = "default",
                workers: Workers = 0, executor: ExecutorName = "auto",
                as_json: Annotated[bool, typer.Option("--json", help="print the summary as JSON")] = False):
    """What the tasks demand, measured by probes that read ground truth (nothing, stale-oracle, fresh-oracle):
    their SR per task, each displacement's properties, and the task set's targets, met or not (also written to
    OUT/probe.txt and OUT/probe.json)."""
    import json

    from .outputs import check_out_dir
    from .tasks_cmd import probe, write_probe_summary

    check_out_dir(out)
    summary = probe(selector, out, seeds=seeds, workers=workers, executor=executor, resume=resume,
                    overwrite=overwrite, noise=noise, progress=lambda m: typer.echo(m, err=True))
    text = write_probe_summary(out, summary)
    typer.echo(json.dumps(summary, indent=1) if as_json else text.rstrip("\n"))


@app.command("run")
def run(method: Annotated[str, typer.Option(help="expert, hitmem, delta, conceptgraphs, dovsg, dynamem, all (the "
                                                 "five memory methods, each in OUT/<method>), or package.module:Class")]
        = "expert",
        tasks: Annotated[str, typer.Option(help="dyna (dyna-v1: the frozen v1 set), smoke, houses, a glob, a "
                                                "file, or ids a,b")] = "smoke",
        out: Annotated[Path, typer.Option(help="run folder: episodes.jsonl, summary.csv, table.md")] = RUN_DIR,
        seeds: Annotated[int, typer.Option(min=1, help="seeds per task")] = 1,
        instructions: Annotated[str, typer.Option(help="clear, medium, vague, a list, or all")] = "clear",
        overwrite: Annotated[bool, typer.Option(help="replace an existing episodes.jsonl")] = False,
        resume: Annotated[bool, typer.Option(help="keep the episodes already in OUT, run the rest (a larger "
                                                  "--seeds extends the run)")] = False,
        workers: Workers = 0, executor: ExecutorName = "auto", address: RayAddress = None,
        planner: Annotated[str, typer.Option(help="instruction planner: rule, llm or oracle")] = "rule",
        noise: Annotated[str, typer.Option(help="perception noise: default or none")] = "default",
        set_: Annotated[list[str] | None, typer.Option("--set", help="method parameter key=value (repeatable)")]
        = None, cache_dir: CacheDir = None, no_cache: NoCache = False,
        record: Annotated[bool, typer.Option(help="record every episode: OUT/videos/*.gif, OUT/traces/*.json")]
        = False, llm_cache: LLMCache = None):
    """Run a method on tasks: a live bar (a line per episode off a terminal), then SR / SPL / GCR per method."""
    from .bench.progress import RunDisplay

    with RunDisplay(typer.echo) as display:
        display.phase("checking options and tasks")
        _llm_cache(llm_cache)
        rows = _run(display, method, tasks, out, seeds, instructions, overwrite, resume, workers, executor, address,
                    planner, noise, set_ or [], cache_dir, no_cache, record)
    from .bench.metrics import summary_lines

    typer.echo("")
    for line in summary_lines(rows):
        typer.echo(line)
    errors = sum(bool(r["error"]) for r in rows)
    folders = f"{out}/<method>" if method == "all" else str(out)
    typer.echo(f"{len(rows)} episodes, {errors} errors -> {folders}/episodes.jsonl, summary.csv, table.md "
               "(the per-category table)")
    if errors:
        raise typer.Exit(1)


def _run(display, method, tasks, out, seeds, instructions, overwrite, resume, workers, executor, address, planner,
         noise, sets, cache_dir, no_cache, record) -> list[dict]:
    """``hitmem run``'s work: every check first, then each method's run; returns all rows."""
    from .agent import noise_config
    from .agent.cache import make_room, set_cache_dir
    from .bench.executors import make_executor
    from .bench.methods import MEMORY_METHODS
    from .bench.runner import check_method_options, check_planner, load_tasks, parse_levels, parse_sets
    from .bench.runner import run as run_all
    from .outputs import check_out_dir

    check_out_dir(out)
    set_cache_dir(cache_dir, no_cache)  # before any episode: pool workers inherit the environment
    methods = list(MEMORY_METHODS) if method == "all" else [method]
    check_planner(planner)
    noise_config(noise, {})  # an unknown --noise fails here, not in every episode
    levels = parse_levels(instructions)
    options = {"planner": planner, "noise": noise, "params": parse_sets(sets)}
    make_executor(executor, workers, address)  # unknown executor, --address without ray, no Ray: fail first
    for m in methods:  # unknown method, planner or parameter: fail before loading anything
        check_method_options(m, options)
    selected = load_tasks(tasks)
    if len(methods) > 1:  # the methods replay the same pre-explorations, one after another
        make_room(((noise, m, [t.id for t in selected]) for m in methods), seeds, display)
    rows = []
    for m in methods:
        folder = out / m if method == "all" else out
        if len(methods) > 1:
            display(f"--- {m} -> {folder}")
        rows += run_all(m, selected, folder, seeds=seeds, levels=levels, overwrite=overwrite, resume=resume,
                        workers=workers, executor=executor, address=address, progress=display, options=options,
                        record=folder if record else None)[0]
    return rows


@app.command("replay")
def replay(run_dir: Annotated[Path, typer.Argument(help="a run folder (config.json, episodes.jsonl)")],
           task: Annotated[str, typer.Argument(help="task id of one of its episodes")],
           seed: Annotated[int, typer.Option(help="the episode's seed")] = 0,
           level: Annotated[str, typer.Option(help="the episode's instruction level")] = "clear",
           out: Annotated[Path | None, typer.Option(help="folder for videos/ and traces/ (default: RUN_DIR)")]
           = None):
    """Re-run one episode of a finished run with recording on; says whether it reproduces the stored row."""
    from .inspect.replay import replay as run_replay
    from .outputs import check_out_dir

    check_out_dir(out if out is not None else run_dir, "--out" if out is not None else "RUN_DIR")
    report = run_replay(run_dir, task, seed=seed, level=level, out=out)
    for line in report.lines():
        typer.echo(line)
    if not report.matches:
        raise typer.Exit(1)


@app.command("ablate")
def ablate(suite: Annotated[str, typer.Argument(help="components, tracking, decay-scale, descriptions, "
                                                     "descriptions-heldout, generalization, or a YAML")],
           tasks: Annotated[str | None, typer.Option(help="replace the suite's task selector")] = None,
           seeds: Annotated[int, typer.Option(min=1, help="seeds per task (3: the paired intervals need them)")]
           = 3,
           out: Annotated[Path, typer.Option(help="OUT/<suite>/<variant>/ run folders")] = Path("runs/ablate"),
           workers: Workers = 0, executor: ExecutorName = "auto", address: RayAddress = None,
           resume: Annotated[bool, typer.Option(help="keep finished episodes, run the rest")] = False,
           overwrite: Annotated[bool, typer.Option(help="replace existing variant runs")] = False,
           cache_dir: CacheDir = None, no_cache: NoCache = False, llm_cache: LLMCache = None):
    """Run an ablation suite (variants of a method as config overrides) and print its table."""
    from .agent.cache import set_cache_dir
    from .bench.executors import make_executor
    from .bench.progress import RunDisplay
    from .bench.suites import load_suite, run_suite
    from .outputs import check_out_dir

    with RunDisplay(typer.echo) as display:
        display.phase("checking the suite, options and tasks")
        check_out_dir(out)
        set_cache_dir(cache_dir, no_cache)
        _llm_cache(llm_cache)
        make_executor(executor, workers, address)
        table = run_suite(load_suite(suite), out, tasks=tasks, seeds=seeds, workers=workers, executor=executor,
                          address=address, resume=resume, overwrite=overwrite, progress=display)
    typer.echo("")
    typer.echo(table, nl=False)


@app.command("reproduce")
def reproduce_cmd(out: Annotated[Path, typer.Option(help="the reproduction: a folder per part, report/ with "
                                                         "claims.md")] = Path("runs/reproduce"),
                  seeds: Annotated[int, typer.Option(min=1, help="seeds per task")] = 3,
                  only: Annotated[str | None, typer.Option(help="comma list of parts: table2, components, tracking, "
                                                                "generalization, descriptions, descriptions-heldout, "
                                                                "decay-scale, probes (default: all)")] = None,
                  tasks: Annotated[str | None, typer.Option(help="replace every part's task selector (smoke: a "
                                                                 "quick end-to-end check)")] = None,
                  workers: Workers = 0, executor: ExecutorName = "auto", address: RayAddress = None,
                  resume: Annotated[bool, typer.Option(help="keep every finished episode, run the rest")] = False,
                  overwrite: Annotated[bool, typer.Option(help="run every episode again")] = False,
                  dry_run: Annotated[bool, typer.Option(help="print the configurations, the runs each feeds and "
                                                             "their episodes (done / to run); run nothing")]
                  = False,
                  report_only: Annotated[bool, typer.Option(help="write the report and claims.md of the runs "
                                                                 "done so far (a reproduction still running, or "
                                                                 "killed); run nothing")] = False,
                  cache_dir: CacheDir = None, no_cache: NoCache = False, llm_cache: LLMCache = None):
    """The paper's suites in one command (Table 2, Tables 3-6, Fig. 5, the probes), each episode run once and
    shared by every table it belongs to; resumable; ends with the report and claims.md."""
    from .agent.cache import set_cache_dir
    from .bench.progress import RunDisplay
    from .bench.reproduce import parse_only, plan, plan_lines, report_so_far, reproduce
    from .outputs import check_out_dir

    parts = parse_only(only)
    if dry_run:
        for line in plan_lines(out, plan(parts, tasks, typer.echo)[0], seeds):
            typer.echo(line)
        return
    if report_only:
        if not out.is_dir():
            from .errors import HitmemError

            raise HitmemError(f"{out}: no such folder (--report-only reads a reproduction)")
        files = report_so_far(out, parts, tasks, seeds, typer.echo)
        typer.echo(files[0].read_text(), nl=False)
        typer.echo(f"{len(files)} files -> {out / 'report'}")
        return
    with RunDisplay(typer.echo) as display:
        display.phase("checking the parts, options and tasks")
        check_out_dir(out)
        set_cache_dir(cache_dir, no_cache)
        _llm_cache(llm_cache)
        files = reproduce(out, parts=parts, tasks=tasks, seeds=seeds, workers=workers, executor=executor,
                          address=address, resume=resume, overwrite=overwrite, progress=display)
    typer.echo("")
    typer.echo(files[0].read_text(), nl=False)
    typer.echo(f"{len(files)} files -> {out / 'report'}")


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
               fmt: Annotated[str, typer.Option("--format", help="comma list of md, csv, tex")] = "md,csv,tex",
               strict: Annotated[bool, typer.Option(help="exit 1 when a run is incomplete or had a torn line")]
               = False):
    """Rebuild the paper's tables (Table 2, the suites) and figures from episodes.jsonl files alone; says what it
    read (episodes per run against its config) and warns about incomplete runs."""
    from .outputs import check_out_dir
    from .report import report

    check_out_dir(out)
    notes: list[str] = []
    files = report(dirs, out, formats=tuple(f.strip() for f in fmt.split(",") if f.strip()), notes=notes)
    warnings = [n for n in notes if n.startswith("warning:")]
    for n in notes:
        typer.echo(n, err=n in warnings)
    for p in files:
        typer.echo(str(p))
    if warnings:
        typer.echo(f"{len(warnings)} warning(s): the tables above rest on the rows that are there", err=True)
        if strict:
            raise typer.Exit(1)


@app.command("plan")
def plan(instruction: Annotated[str, typer.Argument(help="the instruction, quoted")],
         planner: Annotated[str, typer.Option(help="rule, llm or oracle")] = "rule",
         task: Annotated[str | None, typer.Option(help="task id (the oracle needs one)")] = None,
         as_json: Annotated[bool, typer.Option("--json", help="print JSON")] = False, llm_cache: LLMCache = None,
         explain: Annotated[bool, typer.Option("--explain", help="print how each clause and phrase was read, "
                                                                  "with the embedding's scores (rule planner)")]
         = False):
    """Turn an instruction into sub-goals (after the plan checker's repairs)."""
    from .plan_cmd import explain_lines, plan_text

    _llm_cache(llm_cache)
    r = plan_text(instruction, planner, task=task, explain=explain)
    if as_json:
        typer.echo(json.dumps(r))
        return
    for line in explain_lines(r) if explain else ():
        typer.echo(line)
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
                  as_json: Annotated[bool, typer.Option("--json", help="print JSON (with the misses)")] = False,
                  llm_cache: LLMCache = None):
    """A planner's accuracy against the gold sub-goals, per wording level (exact plans and sub-goal LCS)."""
    from .plan_cmd import accuracy_lines, parse_accuracy_report

    _llm_cache(llm_cache)
    r = parse_accuracy_report(tasks, planner)
    if as_json:
        typer.echo(json.dumps(r))
        return
    for line in accuracy_lines(r):
        typer.echo(line)
    for lv, s in r["levels"].items():
        for m in s["misses"]:
            typer.echo(f"miss [{lv}] {m['task']}: {m['instruction']!r} -> {m['predicted']} (gold {m['gold']})")
    for lv, s in (r["heldout"] or {}).get("dev", {}).items():  # the test half's misses are never printed
        for m in s["misses"]:
            typer.echo(f"miss [dev {lv}] {m['task']} ({m['author']}): {m['instruction']!r} -> {m['predicted']} "
                       f"(gold {m['gold']})")


@app.command("demo")
def demo(out: Annotated[Path, typer.Option("--out", help="output folder")] = Path("demo"),
         scene: Annotated[str, typer.Option(help="scene to use")] = "kitchen_1"):
    """A short ground-truth pick-and-place: prints each action and writes the frames to OUT."""
    from .outputs import check_out_dir
    from .scenes_cmd import demo as run

    check_out_dir(out)
    for line in run(out, scene):
        typer.echo(line)
    typer.echo(f"frames in {out}/")


@app.command("explore")
def explore(scene: SceneArg,
            noise: Annotated[str, typer.Option(help="perception noise: none or default")] = "default",
            out: Annotated[Path | None, typer.Option(help="folder for map.png")] = None,
            seed: Annotated[int, typer.Option(help="perception noise seed")] = 0,
            budget: Annotated[int | None, typer.Option(help="exploration step cap (default: 200, x eta in a "
                                                            "house: the house set's budget)")] = None,
            as_json: Annotated[bool, typer.Option("--json", help="print the report as JSON")] = False):
    """Pre-explore a scene, build HitMem's memory from the frames, report its quality against ground truth."""
    from .explore_cmd import explore as run_explore
    from .outputs import check_out_dir

    if out is not None:
        check_out_dir(out)
    report = run_explore(scene, noise=noise, out=out, seed=seed, budget=budget)
    if as_json:
        typer.echo(json.dumps(report))
        return
    for k, v in report.items():
        typer.echo(f"{k:<24}{v}")


def _click_exceptions():
    """Click's exception classes: typer >= 0.2x vendors Click (``typer._click``), older typer uses Click itself."""
    try:
        from typer._click import exceptions
    except ImportError:  # pragma: no cover - older typer
        from click import exceptions
    return exceptions


def _expected(param) -> str:
    """What an option accepts, in words: "an integer >= 1", "an integer from 1 to 400", "a number"."""
    kind = getattr(getattr(param, "type_descriptor", None), "annotation", None)
    lo, hi = (getattr(param, k, None) for k in ("min", "max"))
    if lo is None and hi is None:  # Click's own range types (older typer) keep the bounds on the type
        lo, hi = (getattr(getattr(param, "type", None), k, None) for k in ("min", "max"))
    name = getattr(getattr(param, "type", None), "name", "")
    noun = {int: "an integer", float: "a number", bool: "true or false"}.get(kind) or \
        {"integer": "an integer", "integer range": "an integer", "float": "a number"}.get(name, "")
    if noun and lo is not None and hi is not None:
        return f"{noun} from {lo} to {hi}"
    if noun and (lo is not None or hi is not None):
        return f"{noun} {'>= ' + str(lo) if lo is not None else '<= ' + str(hi)}"
    return noun


def usage_line(e) -> str:
    """A Click usage error (a bad, missing or unknown option) as the project's one line: the command, the option,
    what was given and what it accepts ("hitmem run: --seeds: '0' is not valid: expected an integer >= 1")."""
    from .yamlio import one_line

    exc = _click_exceptions()
    where = f"{e.ctx.command_path}: " if getattr(e, "ctx", None) is not None else ""
    param = getattr(e, "param", None)
    if isinstance(e, exc.BadParameter) and not isinstance(e, exc.MissingParameter) and param is not None:
        name = max(param.opts, key=len) if param.param_type_name == "option" else param.human_readable_name
        cause = e.__cause__
        given = (cause.errors()[0].get("input") if hasattr(cause, "errors") and cause.errors() else None)
        expected = _expected(param)
        if given is not None and expected:
            return one_line(f"{where}{name}: '{given}' is not valid: expected {expected}")
        return one_line(f"{where}{name}: {e.message.rstrip('.')}" + (f" (expected {expected})" if expected else ""))
    text = e.format_message().rstrip(".")
    return one_line(where + text[:1].lower() + text[1:] + (f"; see {e.ctx.command_path} --help" if where else ""))


def main(argv: list[str] | None = None) -> None:
    """Console entry point. The environment is checked before any command runs (``environment.py``); user errors,
    an unusable output path or a full disk, and a bad option become one line and exit code 2. The native
    libraries run one thread each here too, as in pool workers (``worker_init``; an OMP_NUM_THREADS etc. set by
    the user wins)."""
    from .bench.executors import worker_init
    from .environment import check_environment
    from .errors import HitmemError
    from .outputs import disk_error, is_disk_error
    from .yamlio import one_line

    exc = _click_exceptions()
    worker_init()
    try:
        check_environment()
        code = app(args=argv, prog_name="hitmem", standalone_mode=False)
    except HitmemError as e:
        typer.echo(f"error: {one_line(e)}", err=True)  # a flag's value may hold a line break
        code = 2
    except exc.NoArgsIsHelpError as e:  # Click's convention: the help, exit code 2
        typer.echo(e.ctx.get_help())
        code = 2
    except exc.ClickException as e:  # a usage error (bad, missing or unknown option), or a file Click opens
        typer.echo(f"error: {usage_line(e)}", err=True)
        code = 2
    except typer.Abort:
        typer.echo("aborted", err=True)
        code = 130
    except OSError as e:
        if not is_disk_error(e):
            raise
        typer.echo(f"error: {one_line(disk_error(e))}", err=True)
        code = 2
    sys.exit(code if isinstance(code, int) else 0)


if __name__ == "__main__":
    main()
