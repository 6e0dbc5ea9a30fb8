"""Every plan the rule planner makes for the task files and the held-out wordings, as JSON: to tell which
episodes a planner change can touch.

An episode depends on its planner only through the checked plan, so a configuration whose plans are the same in
every field (sub-goals with their sources and landmarks, repairs, error, raw reading) gives the same rows. Run it in
two checkouts and compare:

    PYTHONPATH=/path/to/old python tools/plan_dump.py --out old.json
    python tools/plan_dump.py --out new.json --compare old.json

Keys are ``task|level`` for the task files (``--tasks``, default all) and ``task|level|author`` for the held-out
wordings of the Dyna v2 tasks among them.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from collections import Counter
from pathlib import Path

LEVELS = ("clear", "medium", "vague")


def dump(selector: str) -> dict[str, dict]:
    from hitmem_cli.bench.heldout import load_wordings
    from hitmem_cli.bench.runner import load_tasks
    from hitmem_cli.planning import plan_instruction
    from hitmem_cli.planning.rule import RulePlanner

    planner = RulePlanner()

    def record(text: str, task=None) -> dict:
        p = plan_instruction(planner, text, task=task)
        return {"subgoals": [dataclasses.asdict(s) for s in p.subgoals], "error": p.error,
                "repairs": [str(r) for r in p.repairs], "raw": p.raw}

    tasks = load_tasks(selector)
    out = {f"{t.id}|{lv}": record(getattr(t.instructions, lv), t) for t in tasks for lv in LEVELS}
    v2 = {t.id: t for t in tasks if t.benchmark_version == 3}
    if v2:
        for w in load_wordings(task_ids=list(v2)):
            out[f"{w.task}|{w.level}|{w.author}"] = record(w.text, v2[w.task])
    return out


def compare(old: dict, new: dict) -> list[str]:
    """Per kind of key (task file or held-out, and level): how many plans are the same and how many differ."""
    same, diff = Counter(), Counter()
    for k in sorted(set(old) | set(new)):
        parts = k.split("|")
        kind = ("task file" if len(parts) == 2 else "held-out", parts[1])
        (same if old.get(k) == new.get(k) else diff)[kind] += 1
    return [f"{kind} {lv}: {same[(kind, lv)]} same, {diff[(kind, lv)]} differ"
            for kind, lv in sorted(set(same) | set(diff))]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--tasks", default="all")
    ap.add_argument("--compare", type=Path, help="a dump from another checkout: print what differs")
    a = ap.parse_args(argv)
    plans = dump(a.tasks)
    a.out.write_text(json.dumps(plans, indent=0, sort_keys=True) + "\n")
    print(f"{len(plans)} plans -> {a.out}")
    if a.compare is not None:
        print("\n".join(compare(json.loads(a.compare.read_text()), plans)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
