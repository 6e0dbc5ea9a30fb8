"""``hitmem report``: the paper's tables and figures rebuilt from ``episodes.jsonl`` files alone.

Given run folders (``hitmem run`` outputs, the per-method folders of ``--method all``, or ``hitmem ablate`` suite
folders, found recursively), it writes:

- ``table2.{md,csv,tex}``: SR / SPL / GCR per room category and overall, one row per method (and instruction
  level), the paper's Table 2 layout, from every plain run folder;
- ``<suite>.{md,csv,tex}`` per ablation suite (rows: variants; the paper's Tables 3, 4, 6 and Fig. 5 data);
- figures as PNG: ``table2_sr.png`` (SR per room category and method), ``<suite>.png`` (SR per variant, or SR
  against the suite's ``group_by`` field as curves: the decay-scale plot);
- ``failures.md``: failure reasons per method, counted from the rows.

Every figure carries a 95% bootstrap interval over seeds when there are several seeds (fixed bootstrap seed).
Re-running it on the same rows gives byte-identical files (sorted inputs, no timestamps in the PNGs).
"""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

from .bench.metrics import CATEGORIES, CATEGORY_TITLES, METRICS, Table, aggregate, cell, main_table
from .bench.runner import read_rows
from .bench.suites import suite_rows, suite_table
from .errors import HitmemError

FORMATS = ("md", "csv", "tex")


def find_runs(dirs: list[Path]) -> tuple[list[Path], list[Path]]:
    """(plain run folders, suite folders) under ``dirs``; a suite's variant folders belong to the suite."""
    runs, suites = set(), set()
    for d in dirs:
        d = Path(d)
        if not d.exists():
            raise HitmemError(f"{d}: no such folder")
        for s in d.rglob("suite.json"):
            suites.add(s.parent)
        if (d / "suite.json").exists():
            suites.add(d)
        for e in [*d.rglob("episodes.jsonl")]:
            if not any(s in e.parents for s in suites):
                runs.add(e.parent)
    if not runs and not suites:
        raise HitmemError(f"{', '.join(map(str, dirs))}: no episodes.jsonl found")
    return sorted(runs), sorted(suites)


def _write(table: Table, out: Path, stem: str, formats) -> list[Path]:
    paths = []
    for fmt in formats:
        p = out / f"{stem}.{fmt}"
        p.write_text(table.markdown(with_title=True) if fmt == "md" else table.csv() if fmt == "csv"
                     else table.latex())
        paths.append(p)
    return paths


def _figure():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 9, "svg.hashsalt": "hitmem"})
    return plt


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=120, metadata={"Software": None})
    import matplotlib.pyplot as plt

    plt.close(fig)
    return path


def _errbar(c) -> tuple[float, float]:
    return c.value - c.low, c.high - c.value


def plot_table2(rows: list[dict], path: Path) -> Path:
    """SR per room category (and overall) for each method, grouped bars with 95% intervals."""
    plt = _figure()
    methods = sorted({r["method"] for r in rows if r["instruction_level"] == "clear"}) or sorted(
        {r["method"] for r in rows})
    cats = [c for c in (*CATEGORIES, "overall") if c == "overall" or any(r["category"] == c for r in rows)]
    fig, ax = plt.subplots(figsize=(1.2 + 1.1 * len(cats), 3.2))
    width = 0.8 / max(1, len(methods))
    for i, m in enumerate(methods):
        mine = [r for r in rows if r["method"] == m and r["instruction_level"] == "clear"] or \
               [r for r in rows if r["method"] == m]
        cells = [cell(mine if c == "overall" else [r for r in mine if r["category"] == c], "SR") for c in cats]
        xs = [j + (i - (len(methods) - 1) / 2) * width for j in range(len(cats))]
        err = list(zip(*[_errbar(c) for c in cells], strict=True))
        ax.bar(xs, [c.value for c in cells], width, yerr=err, capsize=2, label=m)
    ax.set_xticks(range(len(cats)), [CATEGORY_TITLES[c] for c in cats])
    ax.set_ylabel("SR (%)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7, ncols=min(5, len(methods)))
    return _save(fig, path)


def plot_suite(root: Path, path: Path) -> Path:
    """SR per variant (bars), or SR against the suite's group_by field (one curve per variant)."""
    plt = _figure()
    suite, rows_by = suite_rows(root)
    g = suite.group_by
    fig, ax = plt.subplots(figsize=(5.0, 3.2))
    if g:
        xs = sorted({r[g] for rows in rows_by.values() for r in rows if g in r})
        for name, rows in rows_by.items():
            pts = [(x, cell([r for r in rows if r.get(g) == x], "SR")) for x in xs]
            pts = [(x, c) for x, c in pts if c.episodes]
            if pts:
                ax.errorbar([x for x, _ in pts], [c.value for _, c in pts],
                            yerr=list(zip(*[_errbar(c) for _, c in pts], strict=True)), marker="o", capsize=2,
                            label=name, linestyle="--" if "no decay" in name else "-")
        ax.set_xlabel(g)
        ax.set_xticks(xs)
    else:
        names = list(rows_by)
        cells = [cell(rows_by[n], "SR") for n in names]
        ax.bar(range(len(names)), [c.value for c in cells], yerr=list(zip(*[_errbar(c) for c in cells],
                                                                          strict=True)), capsize=2)
        ax.set_xticks(range(len(names)), names, rotation=20, ha="right")
    ax.set_ylabel("SR (%)")
    ax.set_ylim(0, 100)
    ax.set_title(suite.title or suite.name, fontsize=9)
    if g:
        ax.legend(fontsize=7)
    return _save(fig, path)


def failure_table(rows: list[dict]) -> Table:
    """Failure reasons per method (sub-goal prefixes dropped: "<Pick, Pen>: not found" counts as "not found")."""
    methods = sorted({r["method"] for r in rows})
    counts = {m: Counter(re.sub(r"<[^>]*>: ", "", str(r.get("failure", ""))) for r in rows if r["method"] == m
                         and not r["success"]) for m in methods}
    reasons = sorted({k for c in counts.values() for k in c}, key=lambda k: (-sum(c[k] for c in counts.values()), k))
    return Table("Failure reasons (episodes)", ["Reason", *methods],
                 [[k, *(str(counts[m][k]) for m in methods)] for k in reasons])


def report(dirs: list[Path], out: Path, formats=FORMATS) -> list[Path]:
    """Write every table and figure for the runs under ``dirs`` into ``out``; returns the files written."""
    bad = [f for f in formats if f not in FORMATS]
    if bad:
        raise HitmemError(f"--format: unknown format '{bad[0]}' (md, csv, tex)")
    runs, suites = find_runs(dirs)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    rows, origin = [], {}
    for d in runs:
        for r in read_rows(d / "episodes.jsonl", warn=lambda s: None):
            key = (r["method"], r["task"], r["seed"], r["instruction_level"])
            if key in origin:
                raise HitmemError(f"{d}/episodes.jsonl: episode {key} is also in {origin[key]}/episodes.jsonl; "
                                  "report one run per method (or use ablate for variants)")
            origin[key] = d
            rows.append(r)
    rows.sort(key=lambda r: (r["method"], r["task"], r["seed"], r["instruction_level"]))
    if rows:
        title = "SR / SPL / GCR by room category (paper Table 2)"
        written += _write(main_table(aggregate(rows), title), out, "table2", formats)
        written.append(plot_table2(rows, out / "table2_sr.png"))
        written += _write(failure_table(rows), out, "failures", ("md",))
    for root in suites:
        suite, _ = suite_rows(root)
        written += _write(suite_table(root), out, suite.name, formats)
        written.append(plot_suite(root, out / f"{suite.name}.png"))
    return written


__all__ = ["report", "find_runs", "failure_table", "METRICS"]
