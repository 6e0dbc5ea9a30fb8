"""Per-frame cost of the ego's pipeline and of HitMem at scale (``make bench``; figures for BENCHMARKS.md).

Two measurements, medians over repeats, nothing asserted, both with a pool worker's thread settings
(``worker_init``), as a worker of ``hitmem run`` has them:

* ``pipeline``: the ego step pipeline as ``hitmem run`` has it: an action, the depth + segmentation pass (no RGB:
  no one reads it), perception (default noise) and HitMem's memory update, per step, on one scene per category
  and on an 8-room house of the house set (1,446 geoms against a room's 300-500);
  with the raw ``mujoco.Renderer`` three-pass fps of the same views (``bench_sim.py``'s definition) and the ratio.
  The ego walks a fixed loop (MoveAhead; RotateLeft after a MoveAhead that was blocked), so every scene sees
  varied views. Every action is a step, with its frame perceived and remembered, as in an episode.
* ``scale``: HitMem's memory update (a 10-detection frame of a small scene, re-observed) and retrieval (the first
  candidate of a search for an object in that scene, right after the update, so it pays for any cache the
  update invalidated) with 50 / 200 / 1000 / 5000 other nodes in memory, built from real text embeddings of
  carrier and object categories on a lattice far from the scene. The memories take turns, 10 frames each
  per round (``--repeats`` rounds), so the machine's slow spells fall on every size alike. ``--sizes-from
  FILE`` (a ``bench_run.py`` JSON of a house-set run) adds the median and largest node counts its episodes with
  the most rooms ended with, so the targets at the 8-room count are measured at a real run's counts.

Usage: python benchmarks/bench_scale.py [pipeline|scale|all] [--repeats 5] [--frames 40] [--scenes a,b] [--sizes 50,200]
       [--sizes-from RUN.json] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from hitmem_cli.bench.executors import worker_init

worker_init()  # a worker's thread settings (one OpenMP/BLAS/torch thread, llvmpipe in the calling thread)

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_sim import raw_all3_fps  # noqa: E402

from hitmem_cli.methods.hitmem import HitMem  # noqa: E402
from hitmem_cli.perception import Frame, NoiseConfig, Observer, get_encoder  # noqa: E402
from hitmem_cli.perception.embeddings import label_text  # noqa: E402
from hitmem_cli.perception.types import Detection, Percept  # noqa: E402
from hitmem_cli.sim.actions import Action  # noqa: E402
from hitmem_cli.sim.env import DynaEnv  # noqa: E402
from hitmem_cli.vocabulary import CATEGORIES  # noqa: E402

SCENES = ["kitchen_1", "living_room_1", "bedroom_1", "bathroom_1", "house_8r_0"]  # + an 8-room house (issue 20)
SIZES = (50, 200, 1000, 5000)


def pipeline(scene: str, frames: int, repeats: int) -> dict[str, float]:
    """Ego steps per second (action + depth/seg render + perception + memory update) and the raw fps."""
    encoder = get_encoder()
    with DynaEnv(scene, render_rgb=False) as env:
        obs, _ = env.reset()
        observer = Observer(NoiseConfig.default(), encoder=encoder, rng=np.random.default_rng(0))
        method = HitMem(encoder)

        def step() -> tuple[float, float, float]:
            """One pipeline step; the seconds of its three parts (action + render, perception, memory)."""
            nonlocal obs
            t0 = time.perf_counter()
            blocked = obs.last_action == "MoveAhead" and not obs.last_success
            obs, *_ = env.step(Action("RotateLeft" if blocked else "MoveAhead"))
            t1 = time.perf_counter()
            percept = observer.observe(Frame.from_observation(obs))
            t2 = time.perf_counter()
            method.observe(percept, "explore")
            return t1 - t0, t2 - t1, time.perf_counter() - t2

        step()  # warm up: the encoder caches its first labels
        rates, parts = [], {"render_ms": [], "perception_ms": [], "memory_ms": []}
        for _ in range(repeats):
            t0 = time.perf_counter()
            for _ in range(frames):
                for k, v in zip(parts, step(), strict=True):
                    parts[k].append(1e3 * v)
            rates.append(frames / (time.perf_counter() - t0))
        raw = raw_all3_fps(env, frames, repeats)
    steps = statistics.median(rates)
    return {"steps_per_s": steps, "raw_all3_fps": raw, "ratio": steps / raw,
            **{k: statistics.median(v) for k, v in parts.items()}, "memory_nodes": len(method.memory)}


def _det(points: np.ndarray, label: str, emb: np.ndarray, tick: int) -> Detection:
    c = points.mean(axis=0)
    return Detection(label=label, score=1.0, mask=None, bbox=(0, 0, 1, 1), points=points, centroid=c,
                     embedding=emb, pixels=400, distance_m=1.5, tick=tick)


def _box(lo, hi, step: float) -> np.ndarray:
    """Points on the top and four sides of a box (what a camera above it sees)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    xs, ys, zs = (np.arange(lo[a], hi[a] + 1e-9, step) for a in range(3))
    top = np.array([(x, y, hi[2]) for x in xs for y in ys])
    sides = [np.array([(x, y, z) for x in xs for z in zs]) for y in (lo[1], hi[1])]
    sides += [np.array([(x, y, z) for y in ys for z in zs]) for x in (lo[0], hi[0])]
    return np.unique(np.round(np.concatenate([top, *sides]), 6), axis=0)


def _percept(tick: int, dets: list[Detection], cam) -> Percept:
    return Percept(tick=tick, cam_pos=np.asarray(cam, float), cam_rot=np.eye(3), detections=tuple(dets), agents=())


class _ScaleCase:
    """HitMem with ``n`` background nodes and the small scene, re-observed one frame at a time."""

    def __init__(self, n: int, encoder):
        self.method = method = HitMem(encoder)
        carriers = sorted(c for c, v in CATEGORIES.items() if v.role == "carrier")
        carried = sorted(c for c, v in CATEGORIES.items() if v.role == "carried" and c != "Mug")
        labels = carriers + carried + ["Mug"]
        self.emb = dict(zip(labels, encoder.encode([label_text(c) for c in labels]), strict=True))
        side = int(np.ceil(np.sqrt(n + 200)))
        cells = [(x, y) for x in range(side) for y in range(side) if not (x < 4 and y < 4)][:n]
        bg = []
        for k, (x, y) in enumerate(cells):  # 1 m lattice from the scene at the origin; boxes never touch
            is_c = k % 2 == 0
            s, label = (0.5, carriers[k % len(carriers)]) if is_c else (0.1, carried[k % len(carried)])
            lo = (4.0 + x, 4.0 + y, 0.0)
            bg.append(_det(_box(lo, (lo[0] + s, lo[1] + s, s), 0.05 if is_c else 0.025), label, self.emb[label], 0))
        for i in range(0, len(bg), 25):
            method.observe(_percept(0, bg[i:i + 25], cam=(0.0, 0.0, 1.5)), "explore")
        self.rng = np.random.default_rng(0)
        self.scene = [(_box((-0.6, -0.4, 0.0), (0.6, 0.4, 0.75), 0.05), "DiningTable")]
        self.scene += [(_box((x, -0.05, 0.75), (x + 0.08, 0.03, 0.85), 0.02), lab)
                       for x, lab in zip(np.linspace(-0.5, 0.4, 9), ["Mug", *carried[:8]], strict=True)]
        self.tick, self.update_ms, self.search_ms = 1, [], []
        method.observe(self._frame(), "explore")

    def _frame(self) -> Percept:
        dets = [_det(p[self.rng.random(len(p)) < 0.8] + self.rng.normal(0, 0.003, (1, 3)), lab, self.emb[lab],
                     self.tick) for p, lab in self.scene]
        return _percept(self.tick, dets, cam=(0.0, -2.0, 1.6))

    def step(self, count: bool = True) -> None:
        """As in an episode: a frame, then a query on the memory it changed."""
        self.tick += 1
        frame = self._frame()
        t0 = time.perf_counter()
        self.method.observe(frame, "execute")
        t1 = time.perf_counter()
        cand = self.method.search("Mug").next()
        t2 = time.perf_counter()
        assert cand is not None and cand.label == "Mug", cand  # the benchmark measured a real retrieval
        if count:
            self.update_ms.append(1e3 * (t1 - t0))
            self.search_ms.append(1e3 * (t2 - t1))

    def figures(self) -> dict[str, float]:
        return {"nodes": len(self.method.memory), "frames": len(self.update_ms),
                "update_ms": statistics.median(self.update_ms), "retrieval_ms": statistics.median(self.search_ms)}


def scale(sizes: tuple[int, ...], repeats: int, frames: int = 10) -> dict[int, dict[str, float]]:
    """Update and retrieval medians with each of ``sizes`` background nodes in HitMem's memory. The memories are
    built first and then take turns, ``frames`` frames each per round, so a slow spell of a shared machine falls on
    every size alike; one frame each before the first round is not counted."""
    encoder = get_encoder()
    cases = {n: _ScaleCase(n, encoder) for n in sizes}
    for case in cases.values():
        case.step(count=False)
    for _ in range(repeats):
        for case in cases.values():
            for _ in range(frames):
                case.step()
    return {n: case.figures() for n, case in cases.items()}


def run_nodes(path: Path, ap: argparse.ArgumentParser) -> dict:
    """The node counts HitMem's memory ended with in the episodes with the most rooms of a ``bench_run.py`` JSON."""
    try:
        d = json.loads(path.read_text())
        r = next(r for r in d["runs"] if r["method"] == "hitmem" and r.get("memory_nodes"))
    except (OSError, ValueError, KeyError, TypeError, StopIteration):
        ap.error(f"--sizes-from: {path} is not a bench_run.py JSON with a HitMem run that reports memory nodes")
    rooms = max(r["memory_nodes"], key=int)
    return {"tasks": d.get("tasks", ""), "rooms": int(rooms), **r["memory_nodes"][rooms]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("part", nargs="?", default="all", choices=["pipeline", "scale", "all"])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--scenes", default=",".join(SCENES), help="the pipeline part's scenes, comma-separated")
    ap.add_argument("--sizes", default=",".join(map(str, SIZES)),
                    help="other-node counts of the scale part, comma-separated (an 8-room house run ends with about "
                         "200: README, the house set's runs)")
    ap.add_argument("--sizes-from", type=Path, help="a bench_run.py JSON: also measure at the node counts of its "
                    "episodes with the most rooms (median and largest)")
    ap.add_argument("--json", type=Path, help="also write the figures here")
    a = ap.parse_args()
    try:
        sizes = tuple(int(x) for x in a.sizes.split(","))
    except ValueError:
        ap.error(f"--sizes: '{a.sizes}' is not a list of node counts")
    out: dict = {}
    if a.sizes_from:
        out["run_nodes"] = run_nodes(a.sizes_from, ap)
        sizes = tuple(sorted({*sizes, int(out["run_nodes"]["median"]), out["run_nodes"]["max"]}))
    if a.part in ("pipeline", "all"):
        print(f"--- ego step pipeline (depth+seg render + perception + HitMem update), median of {a.repeats} x "
              f"{a.frames} steps")
        print(f"{'scene':<15}{'steps/s':>9}{'raw fps':>9}{'ratio':>7}{'render':>9}{'percept':>9}{'memory':>9}"
              f"{'nodes':>7}")
        out["pipeline"] = {}
        for s in a.scenes.split(","):
            r = out["pipeline"][s] = pipeline(s, a.frames, a.repeats)
            print(f"{s:<15}{r['steps_per_s']:>9.1f}{r['raw_all3_fps']:>9.1f}{r['ratio']:>7.2f}"
                  f"{r['render_ms']:>7.1f}ms{r['perception_ms']:>7.1f}ms{r['memory_ms']:>7.1f}ms"
                  f"{r['memory_nodes']:>7}", flush=True)
    if a.part in ("scale", "all"):
        print("--- HitMem with N other nodes in memory: update of a 10-detection frame, first retrieval candidate")
        out["scale"] = scale(sizes, a.repeats)
        base = out["scale"][sizes[0]]
        for n, r in out["scale"].items():
            print(f"{n:>5} nodes (+scene): update {r['update_ms']:6.2f} ms ({r['update_ms'] / base['update_ms']:.2f}x"
                  f" the {sizes[0]}-node cost), retrieval {r['retrieval_ms']:6.3f} ms "
                  f"({r['retrieval_ms'] / base['retrieval_ms']:.2f}x), median of {r['frames']} frames", flush=True)
    if a.json:
        a.json.write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
