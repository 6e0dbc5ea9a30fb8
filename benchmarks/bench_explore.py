"""Pre-exploration cost per scene (``make bench``; figures for BENCHMARKS.md): ego steps, steps per m2 of floor the
ego can stand on, mapped floor and memory recall with perfect perception, as ``hitmem explore SCENE --noise none``
reports them, over the Dyna v2 room scenes, the hand-made houses and the generated house set (each with the budget
``hitmem explore`` gives it: 200 steps, 200 eta for a house). Nothing is asserted; the issues' targets (median
one-room pre-exploration <= 45 steps with recall >= 0.98; an 8-room house's exploration finishes and returns)
are printed beside the figures by ``report.py``, with medians per room count for the house set.

Usage: python benchmarks/bench_explore.py [--scenes a,b,...] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import sys

from hitmem_cli.explore_cmd import explore

ROOMS = [f"{c}_{i}" for c in ("kitchen", "living_room", "bedroom") for i in (1, 2, 3)] + [
    f"bathroom_{i}" for i in (4, 5, 6)]  # the Dyna v2 room scenes
HOUSES = ["house_2", "house_3", "house_4"] + [f"house_{n}r_{k}" for n in (2, 3, 4, 6, 8) for k in range(3)]
KEYS = ("budget", "exploration_steps", "floor_m2", "steps_per_m2", "coverage", "recall", "returned", "stop")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default=",".join(ROOMS + HOUSES))
    ap.add_argument("--json", help="write the figures here")
    args = ap.parse_args(argv)
    rows = {}
    for scene in args.scenes.split(","):
        r = explore(scene, noise="none")
        set_rooms = re.fullmatch(r"house_(\d+)r_\d+", scene)  # the house set: rooms from the name
        rows[scene] = {k: r[k] for k in KEYS} | {"rooms": 1 if not scene.startswith("house_") else
                                                 int(set_rooms.group(1)) if set_rooms else None}
        print(f"{scene:<16}" + "  ".join(f"{k} {rows[scene][k]}" for k in KEYS), flush=True)
    rooms = [r for s, r in rows.items() if not s.startswith("house_")]
    out = {"scenes": rows}
    if rooms:
        out["rooms_median_steps"] = statistics.median(r["exploration_steps"] for r in rooms)
        out["rooms_median_steps_per_m2"] = round(statistics.median(r["steps_per_m2"] for r in rooms), 3)
        out["rooms_min_recall"] = min(r["recall"] for r in rooms)
        print(f"rooms: median {out['rooms_median_steps']} steps, {out['rooms_median_steps_per_m2']} steps/m2, "
              f"min recall {out['rooms_min_recall']}")
    by_rooms = {}
    for n in sorted({r["rooms"] for r in rows.values() if r["rooms"] and r["rooms"] > 1}):
        rs = [r for r in rows.values() if r["rooms"] == n]
        by_rooms[n] = {"scenes": len(rs), "steps": statistics.median(r["exploration_steps"] for r in rs),
                       "max_steps": max(r["exploration_steps"] for r in rs),
                       "budget": statistics.median(r["budget"] for r in rs),
                       "floor_m2": round(statistics.median(r["floor_m2"] for r in rs), 1),
                       "recall": min(r["recall"] for r in rs), "all_returned": all(r["returned"] for r in rs),
                       "all_finished": all(r["stop"] == "no frontier" for r in rs)}
        print(f"{n} rooms: median {by_rooms[n]['steps']} steps (max {by_rooms[n]['max_steps']}), lowest recall "
              f"{by_rooms[n]['recall']}, returned {by_rooms[n]['all_returned']}", flush=True)
    if by_rooms:
        out["house_set_by_rooms"] = by_rooms
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
