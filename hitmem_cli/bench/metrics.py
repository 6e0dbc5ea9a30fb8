"""Benchmark metrics from per-episode rows: SR, SPL and GCR by room category and overall (the paper's Table 2).

- SR: percentage of episodes in which every goal condition holds at the end.
- SPL: mean over episodes of S * L* / max(T, L*), in low-level steps, where L* is the expert's step count and T
  the ego's, pre-exploration steps included (as the paper counts them).
- SPL_exec: the same with T the execution steps only (pre-exploration left out), so the exploration's share of
  SPL is visible: SPL_exec - SPL is what the pre-exploration costs. Computed from any row (steps and
  exploration_steps), so runs made before the field existed have it too.
- GCR: goal conditions met / goal conditions in total, summed over all episodes before dividing (ALFRED's form),
  as a percentage. This choice is fixed: summing weights a 4-condition task 4x a 1-condition one.
Error rows (an episode that crashed) count as failures here and are also counted on their own.
With several seeds, each figure is the mean over seeds with a 95% bootstrap interval over the per-seed values.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

CATEGORIES = ("kitchen", "living_room", "bedroom", "bathroom")
CATEGORY_TITLES = {"kitchen": "Kitchen", "living_room": "Living room", "bedroom": "Bedroom", "bathroom": "Bathroom",
                   "house": "House", "overall": "Overall"}
METRICS = ("SR", "SPL", "GCR")  # the paper's, per room category
SPL_EXEC = "SPL_exec"
ALL_METRICS = (*METRICS, SPL_EXEC)  # every cell's figures; tables show SPL_exec once, overall


@dataclass(frozen=True)
class Cell:
    """One aggregate: mean over seeds (percent) and a 95% interval (equal to the mean with one seed)."""

    value: float
    low: float
    high: float
    episodes: int
    seeds: int = 1

    def text(self) -> str:
        """"51.67" with one seed, "51.67 [48.3, 55.0]" (the 95% interval) with several."""
        return f"{self.value:.2f}" if self.low == self.high else f"{self.value:.2f} [{self.low:.1f}, {self.high:.1f}]"


def spl_exec(row: dict) -> float:
    """SPL over the execution steps only: the row's, or computed from its steps for rows made before the field
    (a row without step counts, as hand-made ones, has no exploration to leave out: its SPL)."""
    if "spl_exec" in row:
        return float(row["spl_exec"])
    if "steps" not in row or "expert_steps" not in row:
        return float(row["spl"])
    from .episode import spl

    return spl(bool(row["success"]), int(row["expert_steps"]), int(row["steps"]) - int(row.get("exploration_steps", 0)))


def _figures(rows: list[dict]) -> dict[str, float]:
    total = sum(r["goal_total"] for r in rows)
    return {
        "SR": 100.0 * float(np.mean([r["success"] for r in rows])),
        "SPL": 100.0 * float(np.mean([r["spl"] for r in rows])),
        "GCR": 100.0 * sum(r["goal_met"] for r in rows) / total if total else 0.0,
        SPL_EXEC: 100.0 * float(np.mean([spl_exec(r) for r in rows])),
    }


def cell(rows: list[dict], metric: str, n_boot: int = 1000) -> Cell:
    """One metric over rows: the mean over seeds of the per-seed figure, with a 95% bootstrap interval over seeds
    (fixed bootstrap seed: the same rows give the same interval)."""
    if not rows:
        return Cell(0.0, 0.0, 0.0, 0)
    seeds = sorted({r["seed"] for r in rows})
    per_seed = np.array([_figures([r for r in rows if r["seed"] == s])[metric] for s in seeds])
    mean = float(per_seed.mean())
    if len(per_seed) < 2:
        return Cell(mean, mean, mean, len(rows))
    rng = np.random.default_rng(0)
    boot = rng.choice(per_seed, size=(n_boot, len(per_seed)), replace=True).mean(axis=1)
    return Cell(mean, float(np.percentile(boot, 2.5)), float(np.percentile(boot, 97.5)), len(rows), len(seeds))


def task_interval(rows: list[dict], n_boot: int = 2000) -> tuple[float, float, float]:
    """SR (%) of ``rows`` with a 95% bootstrap interval over tasks: a drawn task brings all its episodes (seeds,
    levels), so a point of 12 tasks gets the width 12 tasks give, whatever the seed count (fixed seed: the same
    rows give the same interval). Returns (SR, low, high); (0, 0, 0) without rows."""
    if not rows:
        return 0.0, 0.0, 0.0
    tasks = sorted({r["task"] for r in rows})
    ok = [np.array([bool(r["success"]) for r in rows if r["task"] == t], dtype=float) for t in tasks]
    wins, counts = np.array([o.sum() for o in ok]), np.array([len(o) for o in ok])
    rng = np.random.default_rng(0)
    draw = rng.integers(0, len(tasks), size=(n_boot, len(tasks)))
    boot = 100.0 * wins[draw].sum(axis=1) / counts[draw].sum(axis=1)
    return (100.0 * wins.sum() / counts.sum(), float(np.percentile(boot, 2.5)), float(np.percentile(boot, 97.5)))


def n_notes(counts: dict[str, list[tuple[str, Cell]]]) -> tuple[str, ...]:
    """A table's footer: the episodes (and seeds) behind each cell, one line for all rows when they agree, else
    a line per row; then what a cell and its interval are. ``counts``: row name -> [(column group, its cell)]."""
    def text(pairs):
        return ", ".join(f"{g} {c.episodes}" for g, c in pairs)

    seeds = sorted({c.seeds for pairs in counts.values() for _, c in pairs if c.episodes})
    texts = {name: text(pairs) for name, pairs in counts.items()}
    if len(set(texts.values())) == 1:
        lines = [f"n (episodes per cell, every row): {next(iter(texts.values()))}"]
    else:
        lines = [f"n (episodes per cell), {name}: {t}" for name, t in texts.items()]
    seeds_text = "/".join(map(str, seeds)) or "0"
    return (*lines, f"{seeds_text} seed(s); a cell is the mean over seeds of the per-seed figure, [low, high] its 95% "
                    "bootstrap interval over seeds (with 2+ seeds).")


def aggregate(rows: list[dict]) -> dict[tuple[str, str, str], dict[str, Cell]]:
    """(method, instruction level, category or 'overall') -> metric -> Cell."""
    out = {}
    keys = sorted({(r["method"], r["instruction_level"]) for r in rows})
    for method, level in keys:
        mine = [r for r in rows if r["method"] == method and r["instruction_level"] == level]
        groups = {c: [r for r in mine if r["category"] == c] for c in (*CATEGORIES, "house")}
        groups = {c: g for c, g in groups.items() if g}
        groups["overall"] = mine  # rooms and houses alike (before, houses were silently left out of it)
        for cat, g in groups.items():
            out[(method, level, cat)] = {m: cell(g, m) for m in ALL_METRICS}
    return out


@dataclass(frozen=True)
class Table:
    """A titled table of strings, rendered as markdown, CSV or LaTeX (``hitmem report --format``)."""

    title: str
    header: list[str]
    rows: list[list[str]]
    notes: tuple[str, ...] = ()  # the footer: the n behind the cells, what the intervals are

    def markdown(self, with_title: bool = False) -> str:
        lines = [f"**{self.title}**", ""] if with_title and self.title else []
        lines += ["| " + " | ".join(self.header) + " |", "|---|" + "---:|" * (len(self.header) - 1)]
        lines += ["| " + " | ".join(r) + " |" for r in self.rows]
        if self.notes:
            lines += ["", *(f"{n}  " for n in self.notes[:-1]), self.notes[-1]]
        return "\n".join(lines) + "\n"

    def csv(self) -> str:
        import io

        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(self.header)
        w.writerows(self.rows)
        return buf.getvalue()

    def latex(self) -> str:
        def esc(t: str) -> str:
            return t.replace("\\", "\\textbackslash{}").replace("&", "\\&").replace("%", "\\%").replace("_", "\\_")

        lines = ["% " + self.title, "\\begin{tabular}{l" + "r" * (len(self.header) - 1) + "}", "\\toprule",
                 " & ".join(esc(h) for h in self.header) + " \\\\", "\\midrule"]
        lines += [" & ".join(esc(c) for c in r) + " \\\\" for r in self.rows]
        lines += ["\\bottomrule"]
        lines += [f"\\multicolumn{{{len(self.header)}}}{{l}}{{\\footnotesize {esc(n)}}} \\\\" for n in self.notes]
        lines += ["\\end{tabular}"]
        return "\n".join(lines) + "\n"


def main_table(agg, title: str = "") -> Table:
    """Rows: method (and instruction level); columns: SR / SPL / GCR per room category, then overall (Table 2),
    then the overall SPL_exec."""
    cats = [c for c in (*CATEGORIES, "house", "overall") if any(k[2] == c for k in agg)]
    header = ["Method"] + [f"{CATEGORY_TITLES[c]} {m}" for c in cats for m in METRICS] + [f"Overall {SPL_EXEC}"]
    rows, counts = [], {}
    for method, level in sorted({(k[0], k[1]) for k in agg}):
        cells = [agg[(method, level, c)][m].text() if (method, level, c) in agg else "-" for c in cats
                 for m in METRICS] + [agg[(method, level, "overall")][SPL_EXEC].text()]
        name = method if level == "clear" else f"{method} ({level})"
        rows.append([name, *cells])
        counts[name] = [(CATEGORY_TITLES[c], agg[(method, level, c)]["SR"]) for c in cats if (method, level, c) in agg]
    return Table(title, header, rows, n_notes(counts))


METRIC_NOTES = (
    "SR: % of episodes with every goal condition met. GCR: % of all goal conditions met (summed).",
    "SPL: success x expert steps / ego steps; the ego's pre-exploration counts, so SPL stays low.",
    "SPL_exec: the same over execution steps only (pre-exploration left out).",
)


def summary_lines(rows: list[dict]) -> list[str]:
    """A narrow summary of a run (under 100 columns): overall SR / SPL / GCR per method and instruction level,
    with the episode count, then what the metrics mean. The wide per-category table is table.md's."""
    agg = aggregate(rows)
    keys = sorted({(k[0], k[1]) for k in agg})
    table = [["method", "episodes", *ALL_METRICS]]
    for k in keys:
        cells = agg[(*k, "overall")]
        table.append([k[0] if k[1] == "clear" else f"{k[0]} ({k[1]})", str(cells["SR"].episodes),
                      *(cells[m].text() for m in ALL_METRICS)])
    widths = [max(len(r[i]) for r in table) for i in range(len(table[0]))]
    lines = ["  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths, strict=True)))
             for r in table]
    return lines + list(METRIC_NOTES)


def table_markdown(agg) -> str:
    return main_table(agg).markdown()


def write_summary(rows: list[dict], out: Path) -> tuple[Path, Path, str]:
    """summary.csv (one line per method x level x category x metric) and table.md; returns them and the table."""
    agg = aggregate(rows)
    csv_path, md_path = out / "summary.csv", out / "table.md"
    import io

    from ..outputs import write_atomic

    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["method", "instruction_level", "category", "metric", "value", "ci_low", "ci_high", "episodes"])
    for (method, level, cat), cells in sorted(agg.items()):
        for m, c in cells.items():
            w.writerow([method, level, cat, m, f"{c.value:.4f}", f"{c.low:.4f}", f"{c.high:.4f}", c.episodes])
    write_atomic(csv_path, buf.getvalue())
    table = table_markdown(agg)
    errors = sum(bool(r.get("error")) for r in rows)
    write_atomic(md_path, table + f"\n{len(rows)} episodes, {errors} errors. SR, SPL, GCR in percent; GCR summed "
                                  "over episodes; SPL counts exploration steps, SPL_exec does not; Overall is "
                                  "every episode, rooms and houses.\n")
    return csv_path, md_path, table
