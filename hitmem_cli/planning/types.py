"""Planning data: one sub-goal, a plan, and the planner error.

A ``SubGoal`` is the structured query the paper's planner produces from an instruction (<Pick, Apple, DiningTable>
in its notation). The benchmark's gold format keeps only the verb and the categories it acts on: ``[Pick, X]``,
``[Put, X, R]``, ``[Open, C]``, ``[Close, C]``. Two optional hints travel alongside and are never part of gold:

- ``source``: a carrier the instruction says the object is on / in / taken from ("the toilet paper from the
  shelf" -> Shelf); a retrieval layer can start its search there.
- ``near``: a landmark the instruction places the target next to: the receptacle's for ``Put`` ("the side table
  next to the bed" -> Bed), the object's for ``Pick`` / ``Open`` / ``Close``.

Everything in this package is category-level: no simulator ids, nothing read from a scene.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hitmem_cli.errors import HitmemError

VERBS = ("Pick", "Put", "Open", "Close")
ARITY = {"Pick": 1, "Put": 2, "Open": 1, "Close": 1}


class PlannerError(HitmemError):
    """A plan that cannot be made or checked (bad verb, unknown category, unreachable LLM); one line."""


@dataclass(frozen=True)
class SubGoal:
    """One step of a plan: ``verb`` in ``VERBS``, ``obj`` the category acted on, ``receptacle`` for ``Put`` only."""

    verb: str
    obj: str
    receptacle: str | None = None
    source: str | None = None
    near: str | None = None

    def gold(self) -> list[str]:
        """The gold-format list: ``["Put", "Book", "Sofa"]`` (source and near are hints, not part of gold)."""
        return [self.verb, self.obj] + ([self.receptacle] if self.receptacle is not None else [])

    def describe(self) -> str:
        """``<Put, Book, Sofa>``."""
        return "<" + ", ".join(self.gold()) + ">"

    @classmethod
    def from_gold(cls, item) -> SubGoal:
        """A sub-goal from a gold-format list (``["Pick", "Book"]``); wrong arity or a non-string gives PlannerError.

        Checks only the shape; ``checker.check_plan`` checks verbs and categories against the vocabulary.
        """
        if not isinstance(item, (list, tuple)) or not item or not all(isinstance(x, str) for x in item):
            raise PlannerError(f"sub-goal {item!r}: expected a list of strings like ['Pick', 'Book']")
        verb, *args = item
        want = ARITY.get(verb)
        if want is not None and len(args) != want:
            raise PlannerError(f"sub-goal {list(item)}: {verb} takes {want} argument{'s' if want > 1 else ''}, "
                               f"got {len(args)}")
        if not args:
            raise PlannerError(f"sub-goal {list(item)}: no object")
        return cls(verb, args[0], args[1] if len(args) > 1 else None)


@dataclass
class Plan:
    """A planner's answer: the sub-goals, who made them, and what went wrong or was repaired on the way.

    ``error``: empty, or one line saying why this plan is a fallback / unchecked. ``raw``: the planner's raw
    output when it has one (the LLM's reply text). ``repairs``: what ``check_plan`` changed, one line each.
    """

    subgoals: list[SubGoal]
    planner: str
    error: str = ""
    raw: str = ""
    repairs: list[str] = field(default_factory=list)

    def gold(self) -> list[list[str]]:
        return [sg.gold() for sg in self.subgoals]

    def describe(self) -> str:
        return " ".join(sg.describe() for sg in self.subgoals)
