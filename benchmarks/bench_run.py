"""Wall time of benchmark runs (``make bench``): the methods on the 60 Dyna tasks, 1 seed, N workers; the speed-up
of N workers over one; the peak RSS of a worker.

In order, each in a fresh temporary run folder:

1. speed-up, one worker: HitMem on ``--speedup-tasks`` (default ``--tasks``: the full 60-task run) with one
   worker and a fresh exploration cache, so it pays for every pre-exploration. This process has a worker's thread
   settings (``worker_init``), as ``hitmem run``'s has, so the one-worker run (serial, in this process) is what
   ``hitmem run --workers 1`` does;
2. the full runs: every method of ``--methods`` on ``--tasks`` with ``--workers``, one after the other, sharing
   a fresh exploration cache: the first method pays for the pre-explorations, the others replay them (as
   ``hitmem run --method all`` does). The first, HitMem's, is the same work as step 1 on N workers: the speed-up
   is the ratio of the two walls (with other ``--speedup-tasks`` or methods, HitMem runs once more on N workers);
3. peak RSS: the largest resident set (``VmHWM``) of each kind of process the runs start, sampled from
   ``/proc`` every second while they run: the pool workers, and the encoder service (the one process of a run
   with torch mapped; ``bench.executors``). ``getrusage(RUSAGE_CHILDREN)`` gives the largest of all, as a check.

Each run also reports its frames against the physical limit: the frames its episodes rendered (``timing.frames``
of the rows: ticks of the ego and of the human that drew a depth + segmentation frame; a replayed cached
pre-exploration draws none), the seconds they took inside the episodes (``timing.render_s``), and the ratio of the
episodes' wall time to those frames drawn by raw ``mujoco.Renderer`` (a depth and a segmentation pass per frame,
timed per scene here: ``bench_sim.raw_depth_seg_s``); 1.0 would be an episode that does nothing but render.

Each run also reports the memory's node count at the end of its episodes per room count (``memory_nodes`` of the
rows' ``method_info``, for a method that reports it), which ``bench_scale.py --sizes-from`` measures HitMem at:
``make bench`` runs HitMem on the house set with ``--no-speedup`` for the 8-room count and the house suite's wall.

Prints the figures and, with ``--json``, writes them for ``benchmarks/report.py``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

from hitmem_cli.bench.executors import worker_init

worker_init()  # as `hitmem run` (cli.main): the one-worker run is serial, in this process, on one thread

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_sim import raw_depth_seg_s  # noqa: E402

from hitmem_cli.bench.methods import MEMORY_METHODS  # noqa: E402
from hitmem_cli.bench.runner import load_tasks, run  # noqa: E402


class PeakRSS:
    """Samples the peak resident set of this process's descendants every ``period`` seconds from ``/proc``
    (Linux), by kind: "encoder" for a process with libtorch mapped (the run's encoder service), else "worker"."""

    def __init__(self, period: float = 1.0):
        self.peak_mb = {"worker": 0.0, "encoder": 0.0}
        self._period, self._stop = period, threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()

    @staticmethod
    def _children() -> dict[int, list[int]]:
        kids: dict[int, list[int]] = {}
        for stat in Path("/proc").glob("[0-9]*/stat"):
            try:
                fields = stat.read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            kids.setdefault(int(fields[1]), []).append(int(stat.parent.name))
        return kids

    def sample(self) -> None:
        kids, todo, seen = self._children(), [os.getpid()], []
        while todo:
            for c in kids.get(todo.pop(), []):
                seen.append(c)
                todo.append(c)
        for pid in seen:
            try:
                status = Path(f"/proc/{pid}/status").read_text()
                kind = "encoder" if "libtorch" in Path(f"/proc/{pid}/maps").read_text() else "worker"
            except OSError:  # it ended meanwhile
                continue
            hwm = next((int(line.split()[1]) for line in status.splitlines() if line.startswith("VmHWM:")), 0)
            self.peak_mb[kind] = max(self.peak_mb[kind], hwm / 1024)

    def _loop(self) -> None:
        while not self._stop.wait(self._period):
            self.sample()


def timed_run(method: str, tasks, workers: int) -> dict:
    out = Path(tempfile.mkdtemp(prefix=f"hitmem_bench_{method}_"))
    t0 = time.perf_counter()
    rows, _ = run(method, tasks, out, workers=workers, overwrite=True, progress=lambda s: None)
    wall = time.perf_counter() - t0
    errors = sum(bool(r["error"]) for r in rows)
    return {"method": method, "episodes": len(rows), "workers": workers, "wall_s": round(wall, 1),
            "sr": round(100 * sum(r["success"] for r in rows) / len(rows), 2), "errors": errors, "out": str(out),
            "memory_nodes": nodes_by_rooms(rows), "frames": frame_figures(rows)}


_RAW_S: dict[str, float] = {}


def frame_figures(rows: list[dict]) -> dict[str, float]:
    """The rows' rendered frames against the physical limit (module docstring); {} when no row reports them (the
    expert's and the probes' episodes)."""
    from hitmem_cli.sim.env import DynaEnv

    rows = [r for r in rows if "frames" in (r.get("timing") or {})]
    if not rows:
        return {}
    for scene in sorted({r["scene"] for r in rows} - _RAW_S.keys()):
        with DynaEnv(scene, render_rgb=False) as env:
            env.reset()
            _RAW_S[scene] = raw_depth_seg_s(env, 20, 3)
    frames = sum(r["timing"]["frames"] for r in rows)
    wall = sum(r["wall_s"] for r in rows)
    raw = sum(r["timing"]["frames"] * _RAW_S[r["scene"]] for r in rows)
    return {"frames_per_episode": round(frames / len(rows), 1), "episode_wall_s": round(wall, 1),
            "render_s": round(sum(r["timing"]["render_s"] for r in rows), 1), "raw_frames_s": round(raw, 1),
            "wall_over_raw_frames": round(wall / raw, 2) if raw else None}


def nodes_by_rooms(rows: list[dict]) -> dict[str, dict[str, float]]:
    """The memory's node count at the end of the episodes, per room count: median and largest (``{}`` for a
    method whose rows do not report it)."""
    by: dict[int, list[int]] = {}
    for r in rows:
        n = (r.get("method_info") or {}).get("memory_nodes")
        if n is not None:
            by.setdefault(r.get("rooms") or 1, []).append(n)
    return {str(k): {"episodes": len(v), "median": statistics.median(v), "max": max(v)} for k, v in sorted(by.items())}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--methods", default="all", help="comma list, or all (the five memory methods)")
    ap.add_argument("--tasks", default="dyna")
    ap.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--speedup-tasks", default="", help="task selector for the 1-vs-N comparison (default: --tasks)")
    ap.add_argument("--no-speedup", action="store_true", help="only the full runs (no 1-vs-N comparison)")
    ap.add_argument("--json", type=Path, help="also write the figures here")
    a = ap.parse_args()
    methods = list(MEMORY_METHODS) if a.methods == "all" else a.methods.split(",")
    tasks = load_tasks(a.tasks)
    sub = load_tasks(a.speedup_tasks) if a.speedup_tasks else tasks
    out: dict = {"tasks": a.tasks, "workers": a.workers}

    if not a.no_speedup:
        one_cache = tempfile.mkdtemp(prefix="hitmem_bench_cache1_")
        os.environ["HITMEM_CACHE_DIR"] = one_cache
        one = timed_run("hitmem", sub, 1)
        shutil.rmtree(one_cache, ignore_errors=True)  # a few GB of explorations, read by no one else
        print(f"[speed-up] hitmem, {len(sub)} episodes, 1 worker, fresh exploration cache: {one['wall_s']:.0f} s",
              flush=True)

    os.environ["HITMEM_CACHE_DIR"] = tempfile.mkdtemp(prefix="hitmem_bench_cache_")
    out["runs"] = []
    for m in methods:
        with PeakRSS() as rss:
            r = timed_run(m, tasks, a.workers)
        r["peak_rss_mb"] = {k: round(v, 1) for k, v in rss.peak_mb.items()}
        out["runs"].append(r)
        print(f"[run] {m} on {a.tasks}: {r['episodes']} episodes, {a.workers} workers, wall {r['wall_s'] / 60:.1f} min "
              f"({r['episodes'] / r['wall_s'] * 60:.1f} episodes/min), SR {r['sr']:.1f}%, {r['errors']} errors "
              f"-> {r['out']}", flush=True)
        if r["frames"]:
            f = r["frames"]
            print(f"[run] {m}: {f['frames_per_episode']:g} frames per episode; the episodes' wall "
                  f"{f['episode_wall_s']:.0f} s, {f['render_s']:.0f} s of it rendering, {f['raw_frames_s']:.0f} s for "
                  f"raw mujoco to draw the same frames: {f['wall_over_raw_frames']}x", flush=True)
        for rooms, nodes in r["memory_nodes"].items():
            print(f"[run] {m}, {rooms}-room episodes: memory nodes at the end median {nodes['median']:g}, "
                  f"max {nodes['max']}", flush=True)
    if not a.no_speedup:
        many = out["runs"][0] if methods[0] == "hitmem" and [t.id for t in sub] == [t.id for t in tasks] else None
        if many is None:  # not the first full run: the same work with N workers and a fresh cache of its own
            os.environ["HITMEM_CACHE_DIR"] = tempfile.mkdtemp(prefix="hitmem_bench_cache_")
            many = timed_run("hitmem", sub, a.workers)
        out["speedup"] = {"episodes": len(sub), "one_worker_s": one["wall_s"], "n_workers_s": many["wall_s"],
                          "speedup": round(one["wall_s"] / many["wall_s"], 2)}
        print(f"[speed-up] hitmem, {len(sub)} episodes, fresh exploration cache: 1 worker {one['wall_s']:.0f} s, "
              f"{a.workers} workers {many['wall_s']:.0f} s -> {out['speedup']['speedup']:.2f}x", flush=True)
    total = sum(r["wall_s"] for r in out["runs"])
    out["total_wall_s"] = round(total, 1)
    out["peak_rss_mb"] = {k: max(r["peak_rss_mb"][k] for r in out["runs"]) for k in ("worker", "encoder")}
    out["peak_rss_any_child_mb"] = round(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024, 1)
    print(f"[run] {len(methods)} methods x {len(tasks)} tasks: {total / 60:.1f} min on {a.workers} workers; "
          f"peak RSS of a worker {out['peak_rss_mb']['worker']:.0f} MB, of the encoder service "
          f"{out['peak_rss_mb']['encoder']:.0f} MB (any child: {out['peak_rss_any_child_mb']:.0f} MB)")
    if a.json:
        a.json.write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
