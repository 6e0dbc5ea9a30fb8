"""A priori plan checking: verify each sub-goal's preconditions in order and repair what can be repaired.

The paper lists "no a priori feasibility checking of generated action sequences" among its limitations; this is
that check, made from the plan and the vocabulary alone (no scene). It simulates two things through the plan:
what the hand holds (one object at most) and which receptacles the plan itself has opened or closed.

Validation (raises ``PlannerError``, one line):

- the verb is one of Pick / Put / Open / Close, and the arity fits (``Put`` needs a receptacle, the others none);
- every category is in the vocabulary (did-you-mean on a miss); Pick / Put act on pickupable categories, a Put's
  receptacle can hold things, Open / Close act on openable categories, a ``source`` can hold things;
- ``Put X R`` obeys ``vocabulary.can_place(X, R)`` (the error names both);
- ``Pick Y`` while the hand holds another object, or ``Put X R`` while it holds something other than ``X``.

Repairs (each one appended to ``repairs`` as a line of text):

- ``Put X R`` with an empty hand: insert ``Pick X`` before it (the Put's ``source`` hint carries over);
- ``Pick X`` while already holding ``X``: dropped as a duplicate;
- ``Open C`` while the plan already has C open, ``Close C`` while the plan already closed it: dropped;
- open state, by the gold convention of the task files (read them: the executor of a ``Put`` into, or a ``Pick``
  from, an openable receptacle opens it on the way, so ``[Pick Kettle] [Put Kettle Cabinet]`` is complete as it
  stands, e.g. kitchen_2_t4, kitchen_3_t3, bathroom_2_t1). An explicit ``Open C`` belongs in a plan exactly when
  the plan manages C's state, and then it comes first, before the ``Pick`` of the object that goes in (or the
  ``Pick`` from C), as in kitchen_3_t1 ``[Open Fridge] [Pick Tomato] [Put Tomato Fridge] [Close Fridge]``. So, for
  a use of an openable C that the plan has not opened:

  * an ``Open C`` later in the plan (before any ``Close C``) is moved up in front of the use ("put the tomato in
    the fridge; you'll have to open it first", "put the key chain in the box and leave the box open");
  * otherwise, a ``Close C`` later in the plan means the plan takes charge of C: ``Open C`` is inserted in front
    of the use ("put the kettle away in the cabinet and close it afterwards");
  * otherwise the use is left as it is (implicit open). ``implicit_open=False`` turns that convention off and
    inserts ``Open C`` before every such use of an openable *carrier* (furniture such as Fridge, Cabinet, Drawer;
    an openable carried container such as Box is often open-topped, so it is never forced open).

  An ``Open C`` right after a ``Pick`` ("take the soap, open the drawer and put it in") moves in front of that
  ``Pick``: the object goes into C or came out of it, and the convention opens C first.

  A ``Close C`` the plan never opened C for, with nothing in the hand, means the plan manages C too (no gold plan
  of the task files closes what it did not open): ``Open C`` goes before the ``Pick`` of what came out of C (the
  ``Pick`` whose source is C, else the last ``Pick``, which then gets C as its source): "drawer - soap bar out of
  it and onto the toilet, then close it back up". With no ``Pick`` before it, a ``Close`` stays as it is.

A plan that already satisfies all of this (every gold plan of the task files) comes out unchanged.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

from hitmem_cli.vocabulary import CATEGORIES, can_place, suggest

from .types import ARITY, VERBS, PlannerError, SubGoal


def _category(name: str | None, sg: SubGoal, what: str) -> None:
    if not isinstance(name, str) or name not in CATEGORIES:
        raise PlannerError(f"{sg.describe()}: unknown {what} category '{name}'.{suggest(str(name), CATEGORIES)}")


def validate(sg: SubGoal) -> None:
    """Raise ``PlannerError`` when one sub-goal is malformed on its own (verb, arity, categories, placement)."""
    if sg.verb not in VERBS:
        raise PlannerError(f"{sg.describe()}: unknown verb '{sg.verb}'.{suggest(str(sg.verb), VERBS)} "
                           f"Allowed: {', '.join(VERBS)}")
    if (sg.receptacle is not None) != (ARITY[sg.verb] == 2):
        raise PlannerError(f"{sg.describe()}: {sg.verb} takes {ARITY[sg.verb]} argument"
                           f"{'s' if ARITY[sg.verb] > 1 else ''}")
    _category(sg.obj, sg, "object")
    info = CATEGORIES[sg.obj]
    if sg.verb in ("Pick", "Put") and not info.pickupable:
        raise PlannerError(f"{sg.describe()}: {sg.obj} cannot be picked up")
    if sg.verb in ("Open", "Close") and not info.openable:
        raise PlannerError(f"{sg.describe()}: {sg.obj} cannot be opened or closed")
    if sg.verb == "Put":
        _category(sg.receptacle, sg, "receptacle")
        if sg.receptacle == sg.obj:
            raise PlannerError(f"{sg.describe()}: cannot put {sg.obj} into itself")
        if not CATEGORIES[sg.receptacle].receptacle:
            raise PlannerError(f"{sg.describe()}: {sg.receptacle} holds nothing")
        if not can_place(sg.obj, sg.receptacle):
            raise PlannerError(f"{sg.describe()}: {sg.obj} cannot be placed on/in {sg.receptacle} "
                               "(vocabulary placement rules)")
    if sg.source is not None:
        _category(sg.source, sg, "source")
        if not CATEGORIES[sg.source].receptacle:
            raise PlannerError(f"{sg.describe()}: source {sg.source} holds nothing")
    if sg.near is not None:
        _category(sg.near, sg, "landmark")


def _as_subgoal(item) -> SubGoal:
    return item if isinstance(item, SubGoal) else SubGoal.from_gold(item)


def _used_container(sg: SubGoal) -> str | None:
    """The openable receptacle a Pick or Put acts through (Put into it / Pick from it), if any."""
    if sg.verb == "Put" and CATEGORIES[sg.receptacle].openable:
        return sg.receptacle
    if sg.verb == "Pick" and sg.source is not None and CATEGORIES[sg.source].openable:
        return sg.source
    return None


def _next_state_change(rest: list[SubGoal], cat: str) -> tuple[str, int] | None:
    """The first ``Open cat`` / ``Close cat`` in ``rest``: (verb, index), or None."""
    for k, sg in enumerate(rest):
        if sg.obj == cat and sg.verb in ("Open", "Close"):
            return sg.verb, k
    return None


def _open_for_close(out: list[SubGoal], close: SubGoal, repairs: list[str]) -> None:
    """``Close C`` when the plan never opened C: the thing it handled came out of C ("drawer - soap bar out of it
    and onto the toilet, then close it back up"), so ``Open C`` goes before that thing's ``Pick`` (the one from C,
    else the last one), which gets C as its source. No Pick before it: left as it is ("close the fridge")."""
    picks = [k for k, p in enumerate(out) if p.verb == "Pick"]
    if not picks:
        return
    k = next((k for k in reversed(picks) if out[k].source == close.obj), picks[-1])
    if out[k].source is None and can_place(out[k].obj, close.obj):
        out[k] = replace(out[k], source=close.obj)
    open_sg = SubGoal("Open", close.obj)
    out.insert(k, open_sg)
    repairs.append(f"inserted {open_sg.describe()} before {out[k + 1].describe()}: the plan closes {close.obj} "
                   "it never opened, so what it took came out of it")


def check_plan(subgoals: Iterable[SubGoal | list[str]], *, implicit_open: bool = True
               ) -> tuple[list[SubGoal], list[str]]:
    """Verify a plan's preconditions in order; return ``(repaired sub-goals, repairs)`` or raise ``PlannerError``.

    ``subgoals`` may mix ``SubGoal`` objects and gold-format lists. See the module docstring for the rules.
    """
    todo = [_as_subgoal(s) for s in subgoals]
    for sg in todo:
        validate(sg)
    out: list[SubGoal] = []
    repairs: list[str] = []
    hand: str | None = None
    pick_at: int | None = None  # index in ``out`` of the Pick that put ``hand`` in the hand
    opened: set[str] = set()
    closed: set[str] = set()
    i = 0
    while i < len(todo):
        sg = todo[i]
        rest = todo[i + 1:]
        if sg.verb == "Pick":
            if hand == sg.obj:
                repairs.append(f"dropped {sg.describe()}: {sg.obj} is already in the hand")
                i += 1
                continue
            if hand is not None:
                raise PlannerError(f"{sg.describe()} while holding {hand}: put {hand} somewhere first")
        elif sg.verb == "Put" and hand != sg.obj:
            if hand is not None:
                raise PlannerError(f"{sg.describe()} while holding {hand}, not {sg.obj}")
            pick = SubGoal("Pick", sg.obj, source=sg.source)
            out.append(pick)
            repairs.append(f"inserted {pick.describe()} before {sg.describe()}: the hand must hold {sg.obj}")
            hand, pick_at = sg.obj, len(out) - 1
        elif sg.verb == "Open":
            if sg.obj in opened:
                repairs.append(f"dropped {sg.describe()}: the plan already opened {sg.obj}")
                i += 1
                continue
            opened.add(sg.obj)
            closed.discard(sg.obj)
            if pick_at is not None and pick_at == len(out) - 1:
                # "take the soap, open the drawer and put it in": the Open comes before the Pick, as in the gold
                repairs.append(f"moved {sg.describe()} before {out[pick_at].describe()}: a plan opens a container "
                               "before it picks what goes in or comes out")
                out.insert(pick_at, sg)
                pick_at += 1
                i += 1
                continue
        elif sg.verb == "Close":
            if sg.obj in closed:
                repairs.append(f"dropped {sg.describe()}: the plan already closed {sg.obj}")
                i += 1
                continue
            if sg.obj not in opened and hand is None:
                _open_for_close(out, sg, repairs)
            closed.add(sg.obj)
            opened.discard(sg.obj)

        if sg.verb in ("Pick", "Put"):
            container = _used_container(sg)
            if container is not None and container not in opened:
                at = len(out) if sg.verb == "Pick" else pick_at
                before = sg if sg.verb == "Pick" else out[pick_at]
                change = _next_state_change(rest, container)
                open_sg = SubGoal("Open", container)
                if change is not None and change[0] == "Open":
                    del todo[i + 1 + change[1]]
                    repairs.append(f"moved {open_sg.describe()} before {before.describe()}: {sg.describe()} "
                                   f"needs {container} open")
                elif ((change is not None and change[0] == "Close")
                      or (not implicit_open and CATEGORIES[container].role == "carrier")):
                    why = (f"the plan closes {container} later, so it opens it first" if change is not None
                           else f"{sg.describe()} needs {container} open")
                    repairs.append(f"inserted {open_sg.describe()} before {before.describe()}: {why}")
                else:
                    open_sg = None
                if open_sg is not None:
                    out.insert(at, open_sg)
                    if sg.verb == "Put":
                        pick_at += 1
                    opened.add(container)
                    closed.discard(container)

        if sg.verb == "Pick":
            out.append(sg)
            hand, pick_at = sg.obj, len(out) - 1
        elif sg.verb == "Put":
            out.append(sg)
            hand, pick_at = None, None
        else:
            out.append(sg)
        i += 1
    return out, repairs
