"""Planning: from an instruction to sub-goals (<Pick, X>, <Put, X, R>, <Open, C>, <Close, C>), checked a priori.

Planners (``PLANNERS``; ``make_planner(name, **options)``), each with ``plan(instruction, *, task=None) -> Plan``:

- ``rule``: the offline, deterministic parser (``rule``; grammar in its docstring), lexicon plus an embedding
  fallback through the project's text encoder;
- ``llm``: few-shot prompting of an OpenAI-compatible endpoint (``llm``), optionally falling back to another
  planner;
- ``oracle``: the task's gold sub-goals.

``check_plan`` (``checker``) verifies the preconditions of a plan in order and repairs what it can;
``plan_instruction`` runs a planner and the checker; ``accuracy`` / ``parser_accuracy`` score plans against the
gold sub-goals of task files.

Honesty boundary: planning works on category names only. It may import the vocabulary, the text encoder
(``hitmem_cli.perception.embeddings``), the error type and the registry; never the simulator (``hitmem_cli.sim``),
and it reads nothing of a scene. A test checks this on the import statements.
"""

from __future__ import annotations

from hitmem_cli.registry import Registry

from .checker import check_plan, validate
from .types import ARITY, VERBS, Plan, PlannerError, SubGoal

PLANNERS = Registry("planner")
PLANNERS.register("rule", "hitmem_cli.planning.rule:RulePlanner")
PLANNERS.register("llm", "hitmem_cli.planning.llm:LLMPlanner")
PLANNERS.register("oracle", "hitmem_cli.planning.oracle:OraclePlanner")

LEVELS = ("clear", "medium", "vague")


def make_planner(name: str = "rule", **options):
    """A planner by registered name; bad options give a one-line ``PlannerError``."""
    cls = PLANNERS.get(name)
    try:
        return cls(**options)
    except TypeError as e:
        raise PlannerError(f"planner '{name}': {e}") from None


def _planner(planner):
    return make_planner(planner) if isinstance(planner, str) else planner


def plan_instruction(planner, instruction: str, *, task=None, repair: bool = True) -> Plan:
    """Run ``planner`` (an object or a registered name), then ``check_plan`` when ``repair``.

    A plan the checker rejects is returned unrepaired with the checker's message in ``error`` (after any error
    the planner itself reported, e.g. an LLM fallback).
    """
    plan = _planner(planner).plan(instruction, task=task)
    if repair:
        try:
            plan.subgoals, plan.repairs = check_plan(plan.subgoals)
        except PlannerError as e:
            plan.error = "; ".join(x for x in (plan.error, f"check: {e}") if x)
    return plan


def lcs_length(a: list, b: list) -> int:
    """Length of the longest common subsequence of two sequences."""
    prev = [0] * (len(b) + 1)
    for x in a:
        cur = [0]
        for j, y in enumerate(b):
            cur.append(prev[j] + 1 if x == y else max(prev[j + 1], cur[j]))
        prev = cur
    return prev[-1]


def accuracy(pred: list[SubGoal], gold: list[list[str]]) -> dict:
    """``exact``: the gold-format sequences are equal; ``subgoal_acc``: LCS length / max(len(pred), len(gold))."""
    p = [tuple(sg.gold()) if isinstance(sg, SubGoal) else tuple(sg) for sg in pred]
    g = [tuple(x) for x in gold]
    denom = max(len(p), len(g))
    return {"exact": p == g, "subgoal_acc": lcs_length(p, g) / denom if denom else 1.0}


def score_instruction(planner, text: str, task, repair: bool = True) -> tuple[list[SubGoal], str, dict]:
    """Plan ``text`` for ``task`` and score it against the task's gold sub-goals: (predicted sub-goals, the
    planner's or checker's error, :func:`accuracy`); a planner error counts as an empty plan."""
    try:
        plan = plan_instruction(planner, text, task=task, repair=repair)
        pred, err = plan.subgoals, plan.error
    except PlannerError as e:
        pred, err = [], str(e)
    return pred, err, accuracy(pred, task.subgoals)


def parser_accuracy(tasks, planner, levels=LEVELS, repair: bool = True) -> dict:
    """Score a planner on the instructions of ``tasks`` (``TaskSpec``-like: ``id``, ``instructions``, ``subgoals``).

    Returns level -> ``{"exact": fraction, "subgoal_acc": mean, "n": count, "misses": [(task_id, instruction,
    predicted, gold), ...], "errors": [(task_id, message), ...]}``; a planner error counts as an empty plan.
    """
    planner = _planner(planner)
    tasks = list(tasks)
    out = {}
    for level in levels:
        exact, acc, misses, errors = 0, 0.0, [], []
        for task in tasks:
            text = getattr(task.instructions, level)
            pred, err, score = score_instruction(planner, text, task, repair)
            if err:
                errors.append((task.id, err))
            exact += score["exact"]
            acc += score["subgoal_acc"]
            if not score["exact"]:
                misses.append((task.id, text, [sg.gold() for sg in pred], [list(g) for g in task.subgoals]))
        n = len(tasks)
        out[level] = {"exact": exact / n if n else 0.0, "subgoal_acc": acc / n if n else 0.0, "n": n,
                      "misses": misses, "errors": errors}
    return out


__all__ = ["ARITY", "LEVELS", "PLANNERS", "VERBS", "Plan", "PlannerError", "SubGoal", "accuracy", "check_plan",
           "lcs_length", "make_planner", "parser_accuracy", "plan_instruction", "score_instruction", "validate"]
