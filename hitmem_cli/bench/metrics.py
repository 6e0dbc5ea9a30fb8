"""Benchmark metrics from per-episode rows: SR, SPL and GCR by room category and overall (the paper's Table 2).

- SR: percentage of episodes in which every goal condition holds at the end.
- SPL: mean over episodes of S * L* / max(T, L*), in low-level steps, where L* is the expert's step count and T
  the ego's, pre-exploration steps included (as the paper counts them).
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
METRICS = ("SR", "SPL", "GCR")


@dataclass(frozen=True)
class Cell:
    """One aggregate: mean over seeds (percent) and a 95% interval (equal to the mean with one seed)."""

    value: float
    low: float
    high: float
    episodes: int

    def text(self) -> str:
        """"51.67" with one seed, "51.67 [48.3, 55.0]" (the 95% interval) with several."""
        return f"{self.value:.2f}" if self.low == self.high else f"{self.value:.2f} [{self.low:.1f}, {self.high:.1f}]"


def _figures(rows: list[dict]) -> dict[str, float]:
    total = sum(r["goal_total"] for r in rows)
    return {
        "SR": 100.0 * float(np.mean([r["success"] for r in rows])),
        "SPL": 100.0 * float(np.mean([r["spl"] for r in rows])),
        "GCR": 100.0 * sum(r["goal_met"] for r in rows) / total if total else 0.0,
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
    return Cell(mean, float(np.percentile(boot, 2.5)), float(np.percentile(boot, 97.5)), len(rows))


def aggregate(rows: list[dict]) -> dict[tuple[str, str, str], dict[str, Cell]]:
    """(method, instruction level, category or 'overall') -> metric -> Cell."""
    out = {}
    keys = sorted({(r["method"], r["instruction_level"]) for r in rows})
    for method, level in keys:
        mine = [r for r in rows if r["method"] == method and r["instruction_level"] == level]
        groups = {c: [r for r in mine if r["category"] == c] for c in (*CATEGORIES, "house")}
        groups = {c: g for c, g in groups.items() if g}
        groups["overall"] = [r for r in mine if r["category"] in CATEGORIES] or mine
        for cat, g in groups.items():
            out[(method, level, cat)] = {m: cell(g, m) for m in METRICS}
    return out


@dataclass(frozen=True)
class Table:
    """A titled table of strings, rendered as markdown, CSV or LaTeX (``hitmem report --format``)."""

    title: str
    header: list[str]
    rows: list[list[str]]

    def markdown(self, with_title: bool = False) -> str:
        lines = [f"**{self.title}**", ""] if with_title and self.title else []
        lines += ["| " + " | ".join(self.header) + " |", "|---|" + "---:|" * (len(self.header) - 1)]
        lines += ["| " + " | ".join(r) + " |" for r in self.rows]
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
        lines += ["\\bottomrule", "\\end{tabular}"]
        return "\n".join(lines) + "\n"


def main_table(agg, title: str = "") -> Table:
    """Rows: method (and instruction level); columns: SR / SPL / GCR per room category, then overall (Table 2)."""
    cats = [c for c in (*CATEGORIES, "house", "overall") if any(k[2] == c for k in agg)]
    header = ["Method"] + [f"{CATEGORY_TITLES[c]} {m}" for c in cats for m in METRICS]
    rows = []
    for method, level in sorted({(k[0], k[1]) for k in agg}):
        cells = [agg[(method, level, c)][m].text() if (method, level, c) in agg else "-" for c in cats
                 for m in METRICS]
        rows.append([method if level == "clear" else f"{method} ({level})", *cells])
    return Table(title, header, rows)


def table_markdown(agg) -> str:
    return main_table(agg).markdown()


def write_summary(rows: list[dict], out: Path) -> tuple[Path, Path, str]:
    """summary.csv (one line per method x level x category x metric) and table.md; returns them and the table."""
    agg = aggregate(rows)
    csv_path, md_path = out / "summary.csv", out / "table.md"
    with csv_path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["method", "instruction_level", "category", "metric", "value", "ci_low", "ci_high", "episodes"])
        for (method, level, cat), cells in sorted(agg.items()):
            for m, c in cells.items():
                w.writerow([method, level, cat, m, f"{c.value:.4f}", f"{c.low:.4f}", f"{c.high:.4f}", c.episodes])
    table = table_markdown(agg)
    errors = sum(bool(r.get("error")) for r in rows)
    md_path.write_text(table + f"\n{len(rows)} episodes, {errors} errors. SR, SPL, GCR in percent; GCR summed over "
                               "episodes; SPL counts exploration steps.\n")
    return csv_path, md_path, table
