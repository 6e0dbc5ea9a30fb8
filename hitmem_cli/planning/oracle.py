"""The oracle planner: the task's gold sub-goals, for runs that isolate memory and execution from parsing."""

from __future__ import annotations

from .types import Plan, PlannerError, SubGoal


class OraclePlanner:
    """``plan(instruction, task=task)`` returns ``task.subgoals`` as they are; it never reads the instruction."""

    name = "oracle"

    def plan(self, instruction: str, *, task=None) -> Plan:
        if task is None:
            raise PlannerError("oracle planner: needs the task (its gold sub-goals); pass task=")
        subgoals = getattr(task, "subgoals", None)
        if not subgoals:
            raise PlannerError(f"oracle planner: task {getattr(task, 'id', task)!r} has no sub-goals")
        return Plan([SubGoal.from_gold(list(g)) for g in subgoals], planner=self.name)
