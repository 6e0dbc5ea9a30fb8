"""Write BENCHMARKS.md from the JSON figures of ``make bench`` (bench_sim, bench_scale, bench_explore, bench_run),
with the machine's description and the issues' targets beside the measured values.

Usage: python benchmarks/report.py DIR [--out BENCHMARKS.md]   (DIR holds sim.json, scale.json, run.json,
explore.json, houses.json)
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
from pathlib import Path

import mujoco

from hitmem_cli.sim import gl


def machine() -> list[str]:
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor() or platform.machine()) \
        if Path("/proc/cpuinfo").exists() else platform.processor()
    mem_gb = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
    gl.configure()
    info = gl.renderer_info()
    try:
        gpu = subprocess.run(["nvidia-smi", "--query-gpu=name", "--format=csv,noheader"], capture_output=True,
                             text=True, timeout=20).stdout.strip() or "none"
    except (OSError, subprocess.SubprocessError):
        gpu = "none"
    return [f"- CPU: {cpu}, {os.cpu_count()} cores; memory {mem_gb:.0f} GiB; GPU: {gpu}",
            f"- OpenGL: MUJOCO_GL={info['backend']}, {info['vendor']}, {info['renderer']}, {info['version']}",
            f"- Python {platform.python_version()}, mujoco {mujoco.__version__}, {platform.platform()}"]


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header), *("| " + " | ".join(r) + " |" for r in rows)]


def render(d: Path, cmd: str) -> str:
    sim, scale, runs, expl, houses = (json.loads((d / f).read_text()) if (d / f).exists() else None
                                      for f in ("sim.json", "scale.json", "run.json", "explore.json", "houses.json"))
    lines = ["# Benchmarks", "", f"Made by `{cmd}` (written by `benchmarks/report.py`); medians over repeats, "
             "measured in one run on a shared machine, so compare figures within this file.", "", "## Machine", "",
             *machine(), ""]
    if sim:
        lines += ["## Rendering (400x400)", "", "Frames per second; `ego step` = an action plus RGB + depth + "
                  "segmentation; ratio = ego step / raw three-pass `mujoco.Renderer`; build: seconds from the "
                  "scene YAML to the compiled model (`dm_control.mjcf` composition), once per scene and process.",
                  ""]
        lines += _table(["scene", "geoms", "build s", "raw RGB", "raw 3 passes", "ours depth+seg", "ours all 3",
                         "ego step", "ratio"],
                        [[s, str(r["geoms"]), f"{r['build_s']:.2f}" if "build_s" in r else "-", f"{r['raw_rgb']:.0f}",
                          f"{r['raw_all3']:.0f}", f"{r['depth+seg']:.0f}", f"{r['all3']:.0f}",
                          f"{r['ego_step']:.0f}", f"{r['ratio']:.2f}"] for s, r in sim.items()])
        lines.append("")
    if scale and "pipeline" in scale:
        lines += ["## Ego step pipeline (target >= 40 steps/s per worker)", "",
                  "An action, the depth + segmentation pass (no RGB), perception with the default noise and "
                  "HitMem's memory update, per step (every action is one, as in an episode), during a walk through "
                  "the room, with a pool worker's thread settings.", ""]
        lines += _table(["scene", "steps/s", "raw 3-pass fps", "ratio", "render ms", "perception ms", "memory ms"],
                        [[s, f"{r['steps_per_s']:.1f}", f"{r['raw_all3_fps']:.0f}", f"{r['ratio']:.2f}",
                          f"{r['render_ms']:.1f}", f"{r['perception_ms']:.1f}", f"{r['memory_ms']:.1f}"]
                         for s, r in scale["pipeline"].items()])
        lines.append("")
    if scale and "scale" in scale:
        first, base = next(iter(scale["scale"].items()))
        lines += ["## HitMem at scale (targets at 1000 nodes: update <= 5 ms, retrieval <= 1 ms)", "",
                  "A 10-detection frame re-observed, then a search for one of its objects, with N other nodes; the "
                  "memories take turns, 10 frames each per round, so a slow spell of the machine falls on "
                  "every size alike.", ""]
        lines += _table(["other nodes", "update ms", f"x {first}-node", "retrieval ms", f"x {first}-node"],
                        [[n, f"{r['update_ms']:.2f}", f"{r['update_ms'] / base['update_ms']:.2f}",
                          f"{r['retrieval_ms']:.3f}", f"{r['retrieval_ms'] / base['retrieval_ms']:.2f}"]
                         for n, r in scale["scale"].items()])
        lines.append("")
    if expl:
        lines += explore_section(expl)
    if houses and scale:
        lines += house_scale_section(houses, scale)
    if runs:
        sp = runs["speedup"]
        lines += ["## Benchmark runs (targets: 5 methods x 60 tasks <= 20 min on 2 workers; 2 workers >= 1.8x one; "
                  "peak RSS <= 1.5 GB per worker)", ""]
        rss = runs["peak_rss_mb"]
        if not isinstance(rss, dict):  # a run.json of before the per-kind sampler
            rss = {"worker": rss, "encoder": 0.0}
        lines += _table(["method", "episodes", "workers", "wall (min)", "SR %", "errors", "peak RSS worker / "
                         "encoder (MB)", "frames / episode", "rendering share", "wall / raw frames"],
                        [[r["method"], str(r["episodes"]), str(r["workers"]), f"{r['wall_s'] / 60:.1f}",
                          f"{r['sr']:.2f}", str(r["errors"]),
                          "/".join(f"{v:.0f}" for v in r.get("peak_rss_mb", {}).values()) or "-", *_frames(r)]
                         for r in runs["runs"]])
        lines += ["", f"- all methods: {runs['total_wall_s'] / 60:.1f} min on {runs['workers']} workers (the first "
                  "method pays for the pre-explorations, the others replay them from the exploration cache)",
                  f"- speed-up, HitMem on {sp['episodes']} episodes with a fresh exploration cache (every "
                  f"pre-exploration paid): 1 worker {sp['one_worker_s']:.0f} s, {runs['workers']} workers "
                  f"{sp['n_workers_s']:.0f} s: {sp['speedup']:.2f}x",
                  f"- peak RSS of a worker process: {rss['worker']:.0f} MB; of the encoder service (the one "
                  f"process of a run that loads torch and MiniLM): {rss['encoder']:.0f} MB",
                  "- frames: the depth + segmentation frames an episode rendered (its ticks; a cached "
                  "pre-exploration replays without rendering); rendering share: the seconds they took inside the "
                  "episodes over the episodes' wall time; wall / raw frames: the episodes' wall time over the time "
                  "raw `mujoco.Renderer` takes to draw the same frames (a depth and a segmentation pass each, timed "
                  "per scene; issue 22's target <= 1.5)", ""]
    return "\n".join(lines)


def explore_section(expl: dict) -> list[str]:
    """``bench_explore.py``'s figures: pre-exploration steps per scene, per m2 of floor, mapped floor, recall."""
    lines = ["## Pre-exploration (targets: median one-room <= 45 steps, recall >= 0.98 with noise none)", "",
             "`hitmem explore SCENE --noise none` on the Dyna v2 room scenes and the houses, from the scene's spawn "
             "pose (an episode explores from its task's start pose; `hitmem tasks probe` reports that median): "
             "ego steps with the return to the start pose, floor the ego can stand on, the share of it mapped, "
             "and the memory's recall of the objects the ego saw.", ""]
    lines += _table(["scene", "steps", "floor m2", "steps / m2", "floor mapped", "recall", "stop"],
                    [[s, str(r["exploration_steps"]), f"{r['floor_m2']:.1f}", f"{r['steps_per_m2']:.2f}",
                      f"{r['coverage']:.3f}", f"{r['recall']:.2f}", r["stop"]] for s, r in expl["scenes"].items()
                     if not (r.get("rooms") or 1) > 1])  # the house set: by room count, below
    if "house_set_by_rooms" in expl:
        lines += ["", "The generated house set (`scenes/houses/house_<N>r_<seed>`), per room count: medians over its "
                  "houses, the budget `bench.protocol` gives them (200 eta), the lowest recall.", ""]
        lines += _table(["rooms", "houses", "floor m2", "budget", "steps (max)", "recall (lowest)",
                         "all finished and returned"],
                        [[str(n), str(r["scenes"]), f"{r['floor_m2']:.1f}", f"{r['budget']:g}",
                          f"{r['steps']:g} ({r['max_steps']})", f"{r['recall']:.2f}",
                          "yes" if r["all_returned"] and r["all_finished"] else "no"]
                         for n, r in expl["house_set_by_rooms"].items()])
    if "rooms_median_steps" in expl:
        lines += ["", f"- one-room scenes: median {expl['rooms_median_steps']:g} steps, "
                  f"{expl['rooms_median_steps_per_m2']:.2f} steps per m2, lowest recall {expl['rooms_min_recall']:.2f}"]
    return lines + [""]


def _frames(run: dict) -> list[str]:
    f = run.get("frames") or {}
    if not f:
        return ["-", "-", "-"]
    return [f"{f['frames_per_episode']:g}", f"{f['render_s'] / f['episode_wall_s']:.2f}",
            f"{f['wall_over_raw_frames']:.2f}"]


def house_scale_section(houses: dict, scale: dict) -> list[str]:
    """Issue 20's speed targets at house scale: the ego pipeline in the 8-room house, HitMem's update and retrieval
    at the node counts a real house-set run's 8-room episodes ended with, the house suite's wall time."""
    run = next(r for r in houses["runs"] if r["method"] == "hitmem")
    nodes = scale.get("run_nodes")
    lines = ["## At house scale (targets at the 8-room node count: update <= 5 ms, retrieval <= 1 ms; ego pipeline "
             ">= 30 steps/s in the 8-room house)", "",
             f"HitMem on the house set (`--tasks {houses['tasks']}`, 1 seed, {run['workers']} workers, a fresh "
             f"exploration cache): {run['episodes']} episodes in {run['wall_s'] / 60:.1f} min, SR {run['sr']:.2f}, "
             f"{run['errors']} errors" + (f"; {f['frames_per_episode']:g} frames per episode, wall / raw frames "
                                          f"{f['wall_over_raw_frames']:.2f}" if (f := run.get("frames")) else "")
             + (f"; peak RSS of a worker {rss:.0f} MB" if (rss := run.get("peak_rss_mb", {}).get("worker")) else "")
             + ". The memory's node count at the end of its episodes, by room count:", ""]
    lines += _table(["rooms", "episodes", "median nodes", "largest"],
                    [[k, str(v["episodes"]), f"{v['median']:g}", str(v["max"])]
                     for k, v in run["memory_nodes"].items()])
    lines.append("")
    verdicts = []
    pipe = {s: r for s, r in scale.get("pipeline", {}).items() if s.startswith("house_")}
    for s, r in pipe.items():
        verdicts.append(f"ego pipeline in {s}: {r['steps_per_s']:.1f} steps/s (target 30: "
                        f"{'met' if r['steps_per_s'] >= 30 else 'not met'}), {r['memory_nodes']} nodes after the walk")
    if nodes:
        for label, n in (("median", int(nodes["median"])), ("largest", nodes["max"])):
            r = scale["scale"].get(str(n))
            if r:
                met = r["update_ms"] <= 5 and r["retrieval_ms"] <= 1
                verdicts.append(f"at the {nodes['rooms']}-room {label} count, {n} other nodes: update "
                                f"{r['update_ms']:.2f} ms, retrieval {r['retrieval_ms']:.3f} ms (targets 5 and 1: "
                                f"{'met' if met else 'not met'})")
    return lines + [f"- {v}" for v in verdicts] + [""]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", type=Path)
    ap.add_argument("--out", type=Path, default=Path("BENCHMARKS.md"))
    ap.add_argument("--cmd", default="make bench")
    a = ap.parse_args()
    a.out.write_text(render(a.dir, a.cmd))
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
