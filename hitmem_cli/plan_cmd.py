"""Helpers behind the planning commands: plan one instruction, score a planner on task files. Pure functions that
return plain data (dicts, lists, strings); the CLI layer formats and prints them."""

from __future__ import annotations

from pathlib import Path

from .bench.spec import LEVELS, load_task_file, resolve_tasks
from .planning import make_planner, parser_accuracy, plan_instruction
from .planning.types import PlannerError

ROOT = Path(__file__).resolve().parents[1]


def _planner(planner, options: dict):
    return make_planner(planner, **options) if isinstance(planner, str) else planner


def _load_tasks(selector: str) -> list:
    """Tasks for a selector (``bench.spec.resolve_tasks``: 'dyna', 'all', ids, globs, files, comma lists)."""
    paths = resolve_tasks(selector)
    return [load_task_file(p) for p in paths]


def plan_text(instruction: str, planner="rule", *, task=None, repair: bool = True, explain: bool = False,
              **options) -> dict:
    """Plan one instruction: ``{"instruction", "planner", "subgoals" (gold format), "described", "hints",
    "repairs", "error"}``, and with ``explain`` (the rule planner only) ``"explain": {"clauses": [{"text",
    "read"}], "phrases": [{"phrase", "category", "how", "score"}], "unresolved": [{"phrase", "slot", "best",
    "score"}]}`` (``RulePlanner.explain``).

    ``planner``: a registered name (``rule``, ``llm``, ``oracle``) or a planner object; ``options`` go to its
    constructor (``base_url=``, ``model=``, ``fallback="rule"`` for ``llm``). ``task``: a ``TaskSpec`` or a task
    id (the oracle needs one). ``hints`` lists each sub-goal's ``source`` / ``near`` where the instruction gave them.
    Configuration errors raise ``PlannerError``; a plan the checker rejects comes back with ``error`` set.
    """
    if isinstance(task, str):
        found = _load_tasks(task)
        if len(found) != 1:
            raise PlannerError(f"--task: '{task}' selects {len(found)} tasks, expected one")
        task = found[0]
    p = _planner(planner, options)
    if explain and not hasattr(p, "explain"):
        raise PlannerError(f"--explain: the {getattr(p, 'name', planner)} planner does not explain its reading "
                           "(the rule planner does)")
    plan = plan_instruction(p, instruction, task=task, repair=repair)
    out = {
        "instruction": instruction,
        "planner": plan.planner,
        "subgoals": [sg.gold() for sg in plan.subgoals],
        "described": [sg.describe() for sg in plan.subgoals],
        "hints": [{k: v for k, v in (("source", sg.source), ("near", sg.near)) if v} for sg in plan.subgoals],
        "repairs": list(plan.repairs),
        "error": plan.error,
    }
    if explain:
        ex = p.explain(instruction)
        out["explain"] = {"clauses": ex["clauses"], "unresolved": ex["unresolved"],
                          "phrases": [{"phrase": e.text, "category": e.cat, "how": e.how, "score": round(e.score, 3)}
                                      for e in ex["phrases"]]}
    return out


def explain_lines(r: dict) -> list[str]:
    """``hitmem plan --explain``'s lines: each clause and its reading, each phrase's resolution with its score,
    each phrase the embedding turned down."""
    ex = r["explain"]
    lines = [f"clause '{c['text']}': {c['read'] or 'nothing'}" for c in ex["clauses"]]
    lines += [f"  \"{f['phrase']}\" -> {f['category']} ({f['how']} {f['score']:.2f})" for f in ex["phrases"]]
    lines += [f"  \"{u['phrase']}\" -> nothing as {u['slot']} (best {u['best']} {u['score']:.2f})"
              for u in ex["unresolved"]]
    return lines


def parse_accuracy_report(selector: str = "dyna", planner="rule", *, levels=LEVELS, repair: bool = True,
                          wordings=None, **options) -> dict:
    """Parser accuracy of a planner on the tasks a selector names: ``{"selector", "planner", "tasks", "levels":
    {level: {"exact", "subgoal_acc", "n", "misses": [{"task", "instruction", "predicted", "gold"}], "errors"}},
    "heldout": {"dev" / "test": {level: {"exact", "subgoal_acc", "n", "tasks"}} (dev with its "misses")} or {}}``:
    in-sample (the task files' own wordings), then the held-out wordings of ``wordings`` (default
    ``wordings/heldout/``, ``bench.heldout``) for the selected Dyna v2 tasks.
    """
    bad = [lv for lv in levels if lv not in LEVELS]
    if bad:
        raise PlannerError(f"--levels: unknown level '{bad[0]}' (known: {', '.join(LEVELS)})")
    tasks = _load_tasks(selector)
    p = _planner(planner, options)
    scores = parser_accuracy(tasks, p, levels=tuple(levels), repair=repair)
    return {
        "selector": selector,
        "planner": getattr(p, "name", str(planner)),
        "tasks": len(tasks),
        "levels": {
            lv: {"exact": s["exact"], "subgoal_acc": s["subgoal_acc"], "n": s["n"],
                 "misses": [{"task": t, "instruction": i, "predicted": pr, "gold": g} for t, i, pr, g in s["misses"]],
                 "errors": [{"task": t, "error": e} for t, e in s["errors"]]}
            for lv, s in scores.items()
        },
        "heldout": _heldout(tasks, p, tuple(levels), wordings),
    }


def _heldout(tasks, planner, levels, folder) -> dict:
    """The held-out wordings' figures per half and level (``bench.heldout``), for the selected tasks that have
    wordings; the test half without its misses (never shown: work on a planner looks at the dev half only)."""
    from .bench.heldout import HALVES, WORDINGS_DIR, heldout_accuracy, load_wordings

    folder = WORDINGS_DIR if folder is None else folder
    if not folder.is_dir():
        return {}
    words = load_wordings(folder, [path.stem for path in resolve_tasks("dyna")])
    if not {w.task for w in words} & {t.id for t in tasks}:
        return {}
    shown = folder.relative_to(ROOT) if folder.is_relative_to(ROOT) else folder
    out = {"folder": str(shown), "authors": sorted({w.author for w in words})}
    for half in HALVES:
        scores = heldout_accuracy(planner, tasks, words, half, levels)
        out[half] = {lv: {"exact": s["exact"], "subgoal_acc": s["subgoal_acc"], "n": s["n"], "tasks": s["tasks"],
                          "by_author": s["by_author"],
                          **({"misses": [{"task": t, "author": a, "instruction": i, "predicted": pr, "gold": g}
                                         for t, a, i, pr, g in s["misses"]]} if half == "dev" else {})}
                     for lv, s in scores.items()}
    return out


def accuracy_lines(report: dict) -> list[str]:
    """A small text table of a ``parse_accuracy_report`` (one line per level), for printing."""
    lines = [f"planner {report['planner']} on {report['selector']} ({report['tasks']} tasks)",
             f"{'level':<8} {'exact':>7} {'subgoal':>8} {'n':>4}"]
    for lv, s in report["levels"].items():
        lines.append(f"{lv:<8} {s['exact']:>7.3f} {s['subgoal_acc']:>8.3f} {s['n']:>4}")
    held = report.get("heldout") or {}
    if held:
        lines.append(f"held out ({held['folder']}, authors {', '.join(held['authors'])}; written without the "
                     "planner in view):")
        lines.append(f"{'half':<5} {'level':<8} {'exact':>7} {'subgoal':>8} {'n':>4} {'tasks':>5}  exact by author")
        for half in ("dev", "test"):
            for lv, s in held[half].items():
                lines.append(f"{half:<5} {lv:<8} {s['exact']:>7.3f} {s['subgoal_acc']:>8.3f} {s['n']:>4} "
                             f"{s['tasks']:>5}  " + " ".join(f"{a} {x:.3f}" for a, x in s["by_author"].items()))
    return lines
