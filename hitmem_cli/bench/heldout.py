"""Wordings the planner was not written against: the held-out measure of ``hitmem plan-accuracy`` (issue 21).

The task files' own instructions were written beside the rule grammar, so a planner's accuracy on them is
in-sample. ``wordings/heldout/*.yaml`` holds other instructions for the same tasks (Dyna v2's 72), made by a
procedure that never sees the planner: each file is one author's, written from a brief per task that gives only
the gold sub-goals, where the picked objects are, the categories in the scene and the three levels' definitions
(``wordings/README.md`` has the brief and the rules). Each author wrote one instruction per task and level.

The tasks are split once into a development half and a test half (:func:`split`: the tasks ordered by the SHA-256
of their id, the first half ``dev``), so every wording of a task falls in one half. Work on a planner looks at the
dev half's misses only; ``hitmem plan-accuracy`` prints the test half's figures and never its misses.

A file is a YAML list of ``{task, level, text}``; a bad entry (an unknown task or level, an empty text) is a one-line
``PlannerError`` naming the file and the entry.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from ..planning import LEVELS, score_instruction
from ..planning.types import PlannerError
from ..yamlio import read_yaml

WORDINGS_DIR = Path(__file__).resolve().parents[2] / "wordings" / "heldout"
HALVES = ("dev", "test")


@dataclass(frozen=True)
class Wording:
    task: str
    level: str
    text: str
    author: str  # the file's stem


def load_wordings(folder: Path = WORDINGS_DIR, task_ids=None) -> list[Wording]:
    """Every wording in ``folder``'s YAML files (sorted by file), checked; ``task_ids``: the known task ids."""
    files = sorted(Path(folder).glob("*.yaml"))
    if not files:
        raise PlannerError(f"{folder}: no held-out wordings (*.yaml)")
    known = set(task_ids) if task_ids is not None else None
    out = []
    for f in files:
        data = read_yaml(f, PlannerError)
        if not isinstance(data, list):
            raise PlannerError(f"{f}: expected a list of {{task, level, text}}")
        for i, item in enumerate(data):
            where = f"{f}: entry {i}"
            if not isinstance(item, dict) or set(item) != {"task", "level", "text"}:
                raise PlannerError(f"{where}: expected exactly the keys task, level, text")
            task, level, text = item["task"], item["level"], item["text"]
            if known is not None and task not in known:
                raise PlannerError(f"{where}: unknown task '{task}'")
            if level not in LEVELS:
                raise PlannerError(f"{where}: level '{level}' is not one of {', '.join(LEVELS)}")
            if not isinstance(text, str) or not text.strip():
                raise PlannerError(f"{where}: empty text")
            out.append(Wording(str(task), level, " ".join(text.split()), f.stem))
    return out


def split(task_ids) -> dict[str, str]:
    """task id -> "dev" or "test": the ids ordered by the SHA-256 of the id, the first half (rounded down) dev."""
    ids = sorted(set(task_ids), key=lambda t: hashlib.sha256(t.encode("utf-8")).hexdigest())
    return {t: "dev" if k < len(ids) // 2 else "test" for k, t in enumerate(ids)}


def half_ids(half: str, folder: Path = WORDINGS_DIR) -> list[str]:
    """The task ids of one half (sorted): what the ``heldout-dev`` / ``heldout-test`` task selectors name."""
    if half not in HALVES:
        raise PlannerError(f"held-out half '{half}' is not one of {', '.join(HALVES)}")
    return sorted(t for t, h in split(w.task for w in load_wordings(folder)).items() if h == half)


def authors(folder: Path = WORDINGS_DIR) -> list[str]:
    return sorted(p.stem for p in Path(folder).glob("*.yaml"))


def with_wordings(tasks, author: str, level: str, folder: Path = WORDINGS_DIR) -> list:
    """``tasks`` with their ``level`` instruction replaced by ``author``'s held-out wording (an ablation variant's
    ``wordings``); a task the author wrote nothing for is a one-line error."""
    if author not in authors(folder):
        raise PlannerError(f"wordings: no author '{author}' in {folder} (known: {', '.join(authors(folder))})")
    words = {w.task: w.text for w in load_wordings(folder) if w.author == author and w.level == level}
    missing = next((t.id for t in tasks if t.id not in words), None)
    if missing is not None:
        raise PlannerError(f"wordings: {author} wrote no {level} wording for task '{missing}' (held-out wordings "
                           "cover Dyna v2's tasks)")
    return [t.model_copy(update={"instructions": t.instructions.model_copy(update={level: words[t.id]})})
            for t in tasks]


def heldout_accuracy(planner, tasks, wordings: list[Wording], half: str, levels=LEVELS) -> dict:
    """Exact-plan and sub-goal accuracy of ``planner`` on the wordings of one half whose task is in ``tasks``, per
    level: ``{level: {"exact", "subgoal_acc", "n", "tasks", "by_author": {author: exact}, "misses": [(task, author,
    text, predicted, gold)]}}``; a planner error is an empty plan. The halves are those of every task in
    ``wordings``, whatever ``tasks`` selects."""
    if half not in HALVES:
        raise PlannerError(f"held-out half '{half}' is not one of {', '.join(HALVES)}")
    by_id = {t.id: t for t in tasks}
    halves = split(w.task for w in wordings)
    out = {}
    for level in levels:
        mine = [w for w in wordings if w.level == level and halves[w.task] == half and w.task in by_id]
        exact, acc, misses, per = 0, 0.0, [], {}
        for w in mine:
            task = by_id[w.task]
            pred, _, score = score_instruction(planner, w.text, task)
            exact += score["exact"]
            acc += score["subgoal_acc"]
            per.setdefault(w.author, []).append(score["exact"])
            if not score["exact"]:
                misses.append((w.task, w.author, w.text, [sg.gold() for sg in pred], [list(g) for g in task.subgoals]))
        n = len(mine)
        out[level] = {"exact": exact / n if n else 0.0, "subgoal_acc": acc / n if n else 0.0, "n": n,
                      "tasks": len({w.task for w in mine}),
                      "by_author": {a: sum(v) / len(v) for a, v in sorted(per.items())}, "misses": misses}
    return out


__all__ = ["HALVES", "WORDINGS_DIR", "Wording", "heldout_accuracy", "load_wordings", "split"]
