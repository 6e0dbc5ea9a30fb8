"""Write the briefs the held-out wordings were written from (``wordings/README.md``): per Dyna v2 task its room, gold
sub-goals, where each picked object is when the user speaks, and the categories in its scene; nothing else.

    .venv/bin/python tools/wording_briefs.py --out /tmp/briefs.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def briefs() -> list[dict]:
    from hitmem_cli.bench.runner import load_tasks
    from hitmem_cli.sim.scene import load_scene
    from hitmem_cli.vocabulary import CATEGORIES

    out, scenes = [], {}
    for t in load_tasks("dyna"):
        sc = scenes.setdefault(t.scene, load_scene(t.scene))
        where = {}
        for sg in t.subgoals:
            parent = sc.parents.get(t.targets.get(sg[1])) if sg[0] == "Pick" else None
            if parent is not None:
                cat = sc.catalog[parent].category
                where[sg[1]] = f"{'in' if CATEGORIES[cat].openable else 'on'} the {cat}"
        out.append({"task": t.id, "room": sc.spec.category, "subgoals": [list(s) for s in t.subgoals],
                    "where_the_picked_objects_are": where,
                    "categories_in_the_scene": sorted({e.category for e in sc.catalog.entries.values()}
                                                      - {"Wall", "Floor"})})
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT))
    args.out.write_text(json.dumps(briefs()))
