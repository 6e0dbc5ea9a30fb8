"""Paired comparisons of two runs over the same episodes: is a difference in SR, SPL or GCR separable at this n?

Two runs (two methods, or two variants of a suite) are compared only on the (task, seed, instruction level) keys
both have, so every difference is within an episode, never between different tasks. For each metric:

- the paired difference A - B, in percentage points, of the same figures the tables print (SR and SPL as means over
  episodes, GCR summed over episodes before dividing);
- a 95% paired bootstrap interval: tasks are resampled with replacement, each drawn task bringing all its keys
  (its seeds and levels) from both runs together, so the correlation between a task's seeds counts against the
  interval instead of narrowing it (``n_boot`` = 2000 draws, fixed seed: the same rows give the same interval);
- for SR, the exact McNemar test on the discordant episodes (A succeeded and B failed: ``a_only``; the reverse:
  ``b_only``): the two-sided binomial p-value of ``min(a_only, b_only)`` under Binomial(a_only + b_only, 1/2).

A difference is called separable when its interval excludes 0 (and, for SR, McNemar's p < 0.05 as well); else it
is "not separable at this n", which is a result, not a failure. Beside each comparison, the seed-to-seed flip
rate of each run: of the (task, level) pairs with two or more shared seeds, those whose success differs between
seeds, which is the noise floor a difference of a few episodes sits on. Imports numpy and scipy only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .metrics import METRICS, Table


@dataclass(frozen=True)
class Diff:
    """A - B for one metric, in percentage points, with its 95% paired bootstrap interval."""

    value: float
    low: float
    high: float

    @property
    def separable(self) -> bool:
        return self.low > 0 or self.high < 0

    def text(self) -> str:
        return f"{self.value:+.2f} [{self.low:+.1f}, {self.high:+.1f}]"


@dataclass(frozen=True)
class Paired:
    """The paired comparison of runs A and B (names) over ``keys`` shared episodes of ``tasks`` tasks."""

    a: str
    b: str
    keys: int
    tasks: int
    diffs: dict[str, Diff]
    a_only: int
    b_only: int
    p_mcnemar: float
    a_flips: tuple[int, int] = (0, 0)  # (task, level) pairs whose success differs between A's seeds, of those with 2+
    b_flips: tuple[int, int] = (0, 0)

    @property
    def sr_separable(self) -> bool:
        return self.diffs["SR"].separable and self.p_mcnemar < 0.05


def mcnemar_exact(a_only: int, b_only: int) -> float:
    """Two-sided exact McNemar p-value from the discordant counts."""
    from scipy.stats import binomtest

    n = a_only + b_only
    return 1.0 if n == 0 else float(binomtest(min(a_only, b_only), n, 0.5).pvalue)


def _key(r: dict) -> tuple:
    return r["task"], int(r["seed"]), r["instruction_level"]


def _figures(ok: np.ndarray, spl: np.ndarray, met: np.ndarray, total: np.ndarray) -> np.ndarray:
    """(..., 3): SR, SPL, GCR in percent along the last axis of episode arrays (..., n)."""
    gcr = np.divide(met.sum(-1), total.sum(-1), out=np.zeros(met.shape[:-1]), where=total.sum(-1) > 0)
    return 100.0 * np.stack([ok.mean(-1), spl.mean(-1), gcr], axis=-1)


def paired(a_name: str, a_rows: list[dict], b_name: str, b_rows: list[dict], n_boot: int = 2000) -> Paired | None:
    """A vs B over their shared keys; None when they share none. Two runs of one instruction level each, and not
    the same one (Table 6: clear wording against vague), are paired by task and seed."""
    a = {_key(r): r for r in a_rows}
    b = {_key(r): r for r in b_rows}
    keys = sorted(a.keys() & b.keys())
    if not keys and len({k[2] for k in a}) == 1 and len({k[2] for k in b}) == 1:
        a, b = ({(k[0], k[1], "any level"): r for k, r in x.items()} for x in (a, b))
        keys = sorted(a.keys() & b.keys())
    if not keys:
        return None

    def arrays(rows: dict) -> tuple[np.ndarray, ...]:
        return (np.array([float(rows[k]["success"]) for k in keys]), np.array([float(rows[k]["spl"]) for k in keys]),
                np.array([float(rows[k]["goal_met"]) for k in keys]),
                np.array([float(rows[k]["goal_total"]) for k in keys]))

    xa, xb = arrays(a), arrays(b)
    point = _figures(*xa) - _figures(*xb)
    tasks = sorted({k[0] for k in keys})
    members = [np.array([i for i, k in enumerate(keys) if k[0] == t]) for t in tasks]
    rng = np.random.default_rng(0)
    boot = np.empty((n_boot, 3))
    for j in range(n_boot):
        idx = np.concatenate([members[i] for i in rng.integers(0, len(tasks), len(tasks))])
        boot[j] = _figures(*(x[idx] for x in xa)) - _figures(*(x[idx] for x in xb))
    lo, hi = np.percentile(boot, 2.5, axis=0), np.percentile(boot, 97.5, axis=0)
    diffs = {m: Diff(float(point[i]), float(lo[i]), float(hi[i])) for i, m in enumerate(METRICS)}
    a_only = int(((xa[0] == 1) & (xb[0] == 0)).sum())
    b_only = int(((xa[0] == 0) & (xb[0] == 1)).sum())
    return Paired(a_name, b_name, len(keys), len(tasks), diffs, a_only, b_only, mcnemar_exact(a_only, b_only),
                  flips(a, keys), flips(b, keys))


def flips(rows: dict, keys: list[tuple]) -> tuple[int, int]:
    """(task, level) pairs whose success differs between their seeds, and those with two or more seeds."""
    outcomes: dict[tuple, set] = {}
    seeds: dict[tuple, int] = {}
    for k in keys:
        tl = (k[0], k[2])
        outcomes.setdefault(tl, set()).add(bool(rows[k]["success"]))
        seeds[tl] = seeds.get(tl, 0) + 1
    multi = [tl for tl, n in seeds.items() if n >= 2]
    return sum(len(outcomes[tl]) > 1 for tl in multi), len(multi)


def verdict(p: Paired) -> str:
    """SR's reading: "A > B", "A < B" (separable), or "not separable at this n"."""
    if not p.sr_separable:
        return "not separable at this n"
    return f"{p.a} {'>' if p.diffs['SR'].value > 0 else '<'} {p.b}"


def paired_table(title: str, pairs: list[Paired]) -> Table:
    """One row per comparison: the differences with their intervals, McNemar's counts and p, the verdict."""
    header = ["A vs B", "episodes", *(f"Δ{m}" for m in METRICS), "A only / B only", "McNemar p", "SR verdict",
              "seed flips A / B"]

    def flip_text(f: tuple[int, int]) -> str:
        return f"{f[0]}/{f[1]}" if f[1] else "-"

    rows = [[f"{p.a} vs {p.b}", str(p.keys), *(p.diffs[m].text() for m in METRICS), f"{p.a_only} / {p.b_only}",
             f"{p.p_mcnemar:.3g}", verdict(p), f"{flip_text(p.a_flips)} / {flip_text(p.b_flips)}"] for p in pairs]
    notes = ("Δ: A - B in percentage points over the episodes (task, seed, level) both runs have (two runs of "
             "different levels: task and seed); [low, high]: 95% "
             "paired bootstrap over tasks (a task's seeds and levels drawn together), 2000 draws.",
             "McNemar: exact two-sided test on the episodes only A (or only B) solved. SR verdict: separable when "
             "the interval excludes 0 and p < 0.05; otherwise not separable at this n.",
             "Seed flips: tasks (per level) whose success differs between the run's own seeds, of those with 2+ "
             "seeds: the noise a difference of a few episodes sits on.")
    return Table(title, header, rows, notes)


__all__ = ["Diff", "Paired", "flips", "mcnemar_exact", "paired", "paired_table", "verdict"]
