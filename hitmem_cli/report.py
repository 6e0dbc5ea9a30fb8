"""``hitmem report``: the paper's tables and figures rebuilt from ``episodes.jsonl`` files alone.

Given run folders (``hitmem run`` outputs, the per-method folders of ``--method all``, or ``hitmem ablate`` suite
folders, found recursively), it writes:

- ``table2.{md,csv,tex}``: SR / SPL / GCR per room category and overall, one row per method (and instruction
  level), the paper's Table 2 layout, from every plain run folder;
- ``<suite>.{md,csv,tex}`` per ablation suite (rows: variants; the paper's Tables 3, 4, 6 and Fig. 5 data);
- figures as PNG: ``table2_sr.png`` (SR per room category and method), ``<suite>.png`` (SR per variant, or SR
  against the suite's ``group_by`` field as curves: the decay-scale plot);
- ``failures.md``: failure reasons per method, counted from the rows;
- ``by_rooms.{md,csv,tex}``: when the rows span scenes of several room counts (the house set): SR per room count
  and method (clear wording), with 95% bootstrap intervals over each cell's tasks, as the decay-scale figure's;
- ``table2_paired.{md,csv,tex}`` and ``<suite>_paired.{md,csv,tex}``: paired differences over the shared
  (task, seed, level) keys with 95% paired bootstrap intervals and exact McNemar p-values (``bench.paired``):
  every pair of methods in Table 2 (the higher SR first), each variant of a suite against its first variant (the
  ``full`` row), and which differences are separable at this n.

Every figure carries a 95% bootstrap interval over seeds when there are several seeds (fixed bootstrap seed), and
says its n: every table's footer gives the episodes behind each cell and the seeds, every figure's caption the
episodes behind each bar or point. It also says what it read (``notes``): per run folder the rows against the
episodes its ``config.json`` asks for, torn last lines dropped (a run killed mid-write), and a warning per run
that is incomplete, so a half-finished run never reads as a finished one (``hitmem report --strict`` exits 1 on
any warning). Re-running it on the same rows gives byte-identical files (sorted inputs, no timestamps in the
PNGs).
"""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

from .bench.metrics import CATEGORIES, CATEGORY_TITLES, METRICS, Table, aggregate, cell, main_table, task_interval
from .bench.paired import paired, paired_table
from .bench.runner import read_config, read_rows
from .bench.suites import suite_rows, suite_table
from .errors import HitmemError

FORMATS = ("md", "csv", "tex")


def find_runs(dirs: list[Path]) -> tuple[list[Path], list[Path]]:
    """(plain run folders, suite folders) under ``dirs``; a suite's variant folders belong to the suite; a folder
    whose name starts with "." is no run (``hitmem reproduce`` keeps its shared episodes in ``.episodes/``)."""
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
            hidden = any(part.startswith(".") for part in e.relative_to(d).parts[:-1])  # hitmem reproduce's store
            if not hidden and not any(s in e.parents for s in suites):
                runs.add(e.parent)
    if not runs and not suites:
        raise HitmemError(f"{', '.join(map(str, dirs))}: no episodes.jsonl found")
    return sorted(runs), sorted(suites)


def read_run(folder: Path, notes: list[str]) -> list[dict]:
    """A run folder's rows; says in ``notes`` how many against what its config asks for, and warns (a line
    starting "warning:") about a torn last line or an incomplete run."""
    path = Path(folder) / "episodes.jsonl"
    rows = read_rows(path, warn=notes.append)
    config = read_config(folder)
    try:
        expected = len(config["tasks"]) * int(config["seeds"]) * len(config["levels"])
    except (KeyError, TypeError, ValueError):
        notes.append(f"{folder}: {len(rows)} episodes (no config.json says how many it should have)")
        return rows
    keys = {(t, s, lv) for t in config["tasks"] for s in range(int(config["seeds"])) for lv in config["levels"]}
    have = sum((r["task"], r["seed"], r["instruction_level"]) in keys for r in rows)
    if have < expected:
        notes.append(f"warning: {folder}: {have} of {expected} episodes: the run is incomplete (killed, or still "
                     "running); hitmem run --resume finishes it")
    else:
        notes.append(f"{folder}: {have} of {expected} episodes")
    return rows


def _write(table: Table, out: Path, stem: str, formats) -> list[Path]:
    from .outputs import write_atomic

    paths = []
    for fmt in formats:
        text = table.markdown(with_title=True) if fmt == "md" else table.csv() if fmt == "csv" else table.latex()
        paths.append(write_atomic(out / f"{stem}.{fmt}", text))
    return paths


def _figure():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 9, "svg.hashsalt": "hitmem"})
    return plt


def _save(fig, path: Path, caption: str = "") -> Path:
    """Write the figure (atomically) with ``caption`` under the axes: what the bars or points are and their n."""
    import textwrap

    import matplotlib.pyplot as plt

    from .outputs import atomic_path

    if caption:
        lines = textwrap.wrap(caption, width=int(fig.get_figwidth() * 15))
        fig.text(0.01, 0.01, "\n".join(lines), fontsize=6.5, va="bottom", ha="left", color="0.25")
        fig.tight_layout(rect=(0, 0.035 * len(lines) * 3.2 / fig.get_figheight(), 1, 1))
    else:
        fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=120, metadata={"Software": None})
    plt.close(fig)
    return path


def _n_text(cells: list[tuple[str, object]]) -> str:
    """"Kitchen 15, Overall 60" from (name, Cell) pairs, or "60 each" when they agree."""
    ns = [c.episodes for _, c in cells]
    if len(set(ns)) == 1:
        return f"{ns[0]} each" if ns else "0"
    return ", ".join(f"{name} {c.episodes}" for name, c in cells)


def _seeds_text(cells, over_tasks: bool = False) -> str:
    seeds = sorted({c.seeds for c in cells if c.episodes})
    many = seeds and seeds[-1] > 1
    if over_tasks:  # the whiskers were said in the caption
        return f"{'/'.join(map(str, seeds)) or '0'} seed(s)"
    return (f"{'/'.join(map(str, seeds)) or '0'} seed(s)" +
            ("; whiskers: 95% bootstrap interval over seeds" if many else "; one seed: no interval"))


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
    every = []
    for i, m in enumerate(methods):
        mine = [r for r in rows if r["method"] == m and r["instruction_level"] == "clear"] or \
               [r for r in rows if r["method"] == m]
        cells = [cell(mine if c == "overall" else [r for r in mine if r["category"] == c], "SR") for c in cats]
        every.append(cells)
        xs = [j + (i - (len(methods) - 1) / 2) * width for j in range(len(cats))]
        err = list(zip(*[_errbar(c) for c in cells], strict=True))
        ax.bar(xs, [c.value for c in cells], width, yerr=err, capsize=2, label=m)
    ax.set_xticks(range(len(cats)), [CATEGORY_TITLES[c] for c in cats])
    ax.set_ylabel("SR (%)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7, ncols=min(5, len(methods)))
    per_cat = [(CATEGORY_TITLES[c], every[0][j]) for j, c in enumerate(cats)] if every else []
    same = all([x.episodes for x in cells] == [x.episodes for x in every[0]] for cells in every)
    n = _n_text(per_cat) if same else "differs by method (see table2.md)"
    return _save(fig, path, f"SR: mean over seeds. n (episodes per bar): {n}. {_seeds_text(sum(every, []))}.")


def plot_suite(root: Path, path: Path) -> Path:
    """SR per variant (bars), or SR against the suite's group_by field (one curve per variant)."""
    plt = _figure()
    suite, rows_by = suite_rows(root)
    g = suite.group_by
    fig, ax = plt.subplots(figsize=(5.0, 3.4))
    every = []
    if g:
        xs = sorted({r[g] for rows in rows_by.values() for r in rows if g in r})
        n_x = {x: sorted({len({r["task"] for r in rows if r.get(g) == x}) for rows in rows_by.values()} - {0})
               for x in xs}
        spread = 0.3 if len(xs) < 2 or not all(isinstance(x, int | float) for x in xs) else \
            0.3 * min(b - a for a, b in zip(xs, xs[1:], strict=False))
        markers = "osD^vP*X"
        for i, (name, rows) in enumerate(rows_by.items()):
            pts = [(x, cell(mine, "SR"), task_interval(mine)) for x in xs
                   if (mine := [r for r in rows if r.get(g) == x])]
            every += [c for _, c, _ in pts]
            if pts:  # variants side by side around each x: equal SRs no longer hide each other
                dx = (i - (len(rows_by) - 1) / 2) * spread / max(1, len(rows_by) - 1) if len(rows_by) > 1 else 0
                xpos = [x + dx if isinstance(x, int | float) else xs.index(x) + dx for x, _, _ in pts]
                err = [[max(0.0, c.value - lo) for _, c, (_, lo, _) in pts],
                       [max(0.0, hi - c.value) for _, c, (_, _, hi) in pts]]
                ax.errorbar(xpos, [c.value for _, c, _ in pts], yerr=err,
                            marker=markers[i % len(markers)], markersize=4, capsize=2, label=name,
                            linestyle="--" if "no decay" in name else "-", alpha=0.85)
        base = [r for r in rows_by.get("no decay", []) if xs and r.get(g) == xs[0]]
        if g == "rooms" and base:  # the paper's fixed baseline: the no-decay variant's SR in the smallest scene
            ax.axhline(cell(base, "SR").value, color="0.6", linestyle="--", linewidth=1,
                       label=f"no decay at {xs[0]} room(s)")
        ticks = [x if isinstance(x, int | float) else j for j, x in enumerate(xs)]
        ax.set_xticks(ticks, [f"{x}\n({'/'.join(map(str, n_x[x]))})" for x in xs])
        ax.set_xlabel(g)
        caption = (f"SR against {g}: mean over seeds; bars: 95% bootstrap interval over the point's tasks (a task's "
                   f"seeds drawn together); variants offset sideways around each {g} so equal values stay "
                   f"visible. In parentheses under each {g}: the tasks behind its point; few make a point that cannot "
                   f"separate the variants; which differences are separable is in the suite's _paired table. "
                   f"{_seeds_text(every, over_tasks=True)}.")
    else:
        names = list(rows_by)
        cells = every = [cell(rows_by[n], "SR") for n in names]
        ax.bar(range(len(names)), [c.value for c in cells], yerr=list(zip(*[_errbar(c) for c in cells],
                                                                          strict=True)), capsize=2)
        ax.set_xticks(range(len(names)), names, rotation=20, ha="right")
        n = _n_text(list(zip(names, cells, strict=True)))
        caption = f"SR per variant: mean over seeds. n (episodes per bar): {n}. {_seeds_text(cells)}."
    ax.set_ylabel("SR (%)")
    ax.set_ylim(0, 100)
    ax.set_title(suite.title or suite.name, fontsize=9)
    if g:
        ax.legend(fontsize=6, loc="lower left", ncol=2)
    return _save(fig, path, caption)


def suite_pairs(suite, rows_by: dict[str, list[dict]]) -> list:
    """Every variant with episodes against its reference (its own ``compare_to``, else the suite's, else the first
    variant) over their shared episodes; with a ``group_by``, also within each of its values ("lambda 0.3 [rooms
    8]")."""
    others = [(n, ref) for n in rows_by if (ref := suite.reference_of(n)) != n and rows_by[n] and rows_by.get(ref)]
    g = suite.group_by
    groups = [None] + (sorted({r[g] for rows in rows_by.values() for r in rows if g in r}) if g else [])
    out = []
    for x in groups:
        def of(rows, x=x):
            return rows if x is None else [r for r in rows if r.get(g) == x]

        tag = "" if x is None else f" [{g} {x}]"
        out += [p for n, ref in others
                if (p := paired(n + tag, of(rows_by[n]), ref + tag, of(rows_by[ref]))) is not None]
    return out


def failure_table(rows: list[dict]) -> Table:
    """Failure reasons per method (sub-goal prefixes dropped: "<Pick, Pen>: not found" counts as "not found")."""
    methods = sorted({r["method"] for r in rows})
    counts = {m: Counter(re.sub(r"<[^>]*>: ", "", str(r.get("failure", ""))) for r in rows if r["method"] == m
                         and not r["success"]) for m in methods}
    reasons = sorted({k for c in counts.values() for k in c}, key=lambda k: (-sum(c[k] for c in counts.values()), k))
    n = ", ".join(f"{m} {sum(counts[m].values())} of {sum(r['method'] == m for r in rows)}" for m in methods)
    return Table("Failure reasons (episodes)", ["Reason", *methods],
                 [[k, *(str(counts[m][k]) for m in methods)] for k in reasons],
                 (f"Failed episodes of all episodes, per method: {n}.",))


def rooms_table(rows: list[dict]) -> Table | None:
    """SR per room count (the rows' ``rooms``) and method, clear wording; None when the rows have one room count.
    A cell: "SR [low, high]", the interval a 95% bootstrap over its tasks (``metrics.task_interval``: with 12
    tasks a point the seeds cannot narrow much)."""
    rows = [r for r in rows if r["instruction_level"] == "clear" and isinstance(r.get("rooms"), int)]
    counts = sorted({r["rooms"] for r in rows})
    if len(counts) < 2:
        return None
    sr = {m: task_interval([r for r in rows if r["method"] == m])[0] for m in {r["method"] for r in rows}}
    methods = sorted(sr, key=lambda m: (-sr[m], m))

    def text(mine: list[dict]) -> str:
        if not mine:
            return "-"
        value, lo, hi = task_interval(mine)
        return f"{value:.1f} [{lo:.0f}, {hi:.0f}]"

    table = [[m, *(text([r for r in rows if r["method"] == m and r["rooms"] == n]) for n in counts),
              text([r for r in rows if r["method"] == m])] for m in methods]
    tasks = {n: len({r["task"] for r in rows if r["rooms"] == n}) for n in counts}
    seeds = sorted({len({r["seed"] for r in rows if r["method"] == m}) for m in methods})
    return Table("SR by room count (clear wording)",
                 ["Method", *(f"{n} room{'s' if n > 1 else ''} SR" for n in counts), "all SR"], table,
                 ("Tasks per column: " + ", ".join(f"{n} rooms {k}" for n, k in tasks.items()) +
                  f"; seeds per method: {'/'.join(map(str, seeds))}.",
                  "[low, high]: 95% bootstrap interval over the column's tasks (a task's seeds drawn together)."))


def report(dirs: list[Path], out: Path, formats=FORMATS, notes: list[str] | None = None) -> list[Path]:
    """Write every table and figure for the runs under ``dirs`` into ``out``; returns the files written.
    ``notes`` (a list) gets what was read: a line per run folder, warnings starting with "warning:"."""
    notes = [] if notes is None else notes
    bad = [f for f in formats if f not in FORMATS]
    if bad:
        raise HitmemError(f"--format: unknown format '{bad[0]}' (md, csv, tex)")
    runs, suites = find_runs(dirs)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    rows, origin = [], {}
    for d in runs:
        for r in read_run(d, notes):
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
        if (by_rooms := rooms_table(rows)) is not None:
            written += _write(by_rooms, out, "by_rooms", formats)
        clear = {m: [r for r in rows if r["method"] == m and r["instruction_level"] == "clear"]
                 for m in sorted({r["method"] for r in rows})}
        order = sorted((m for m in clear if clear[m]), key=lambda m: -sum(r["success"] for r in clear[m]))
        pairs = [p for i, a in enumerate(order) for b in order[i + 1:]
                 if (p := paired(a, clear[a], b, clear[b])) is not None]
        if pairs:
            written += _write(paired_table("Paired differences between methods (Table 2, clear wording)", pairs),
                              out, "table2_paired", formats)
    for root in suites:
        suite, rows_by = suite_rows(root)
        for folder in sorted({p.parent for p in root.glob("*/episodes.jsonl")}):
            read_run(folder, notes)
        written += _write(suite_table(root), out, suite.name, formats)
        notes += [f"warning: {root}: variant '{n}' has no episodes (hitmem ablate {suite.name} --resume runs it)"
                  for n, rows in rows_by.items() if not rows]
        own = any(v.compare_to for v in suite.variants)
        ref = f"its reference ({suite.reference} unless the suite names another)" if own else suite.reference
        pairs = suite_pairs(suite, rows_by)
        if pairs:
            written += _write(paired_table(f"{suite.title or suite.name}: each variant against {ref}"
                                           + (f", overall and per {suite.group_by}" if suite.group_by else ""),
                                           pairs), out, f"{suite.name}_paired", formats)
        written.append(plot_suite(root, out / f"{suite.name}.png"))
    return written


__all__ = ["report", "find_runs", "failure_table", "rooms_table", "METRICS"]
