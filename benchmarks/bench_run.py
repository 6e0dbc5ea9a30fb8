"""Wall time of a full benchmark run (``make bench``): HitMem on the 60 Dyna tasks, 1 seed, N workers.

Prints the wall time, episodes per minute and the run's SR / SPL / GCR, and leaves the run folder for inspection.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from hitmem_cli.bench.runner import load_tasks, run


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--method", default="hitmem")
    ap.add_argument("--tasks", default="dyna")
    ap.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    out = a.out or Path(tempfile.mkdtemp(prefix="hitmem_bench_"))
    tasks = load_tasks(a.tasks)
    t0 = time.perf_counter()
    rows, _ = run(a.method, tasks, out, workers=a.workers, overwrite=True, progress=lambda s: None)
    wall = time.perf_counter() - t0
    sr = 100 * sum(r["success"] for r in rows) / len(rows)
    print(f"[run] {a.method} on {a.tasks}: {len(rows)} episodes, {a.workers} workers, wall {wall / 60:.1f} min "
          f"({len(rows) / wall * 60:.1f} episodes/min), SR {sr:.1f}% -> {out}")


if __name__ == "__main__":
    main()
