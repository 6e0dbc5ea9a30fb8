"""The paper's claims, one by one, against a ``hitmem reproduce`` folder: ``claims.md``.

Each claim names two runs of one part (a method or a variant; the claim is that A scores above B), the paper's
numbers, and how it is judged from the paired statistics (``bench.paired``, over the (task, seed, level) keys
both runs have):

- ``greater`` (an ordering or an ablation row's direction: A > B): **reproduced** when A - B in SR is separable
  (95% paired bootstrap interval above 0 and McNemar p < 0.05), **refuted** when it is separable the other way,
  else **not separable at this n**;
- ``robust`` (the paper's "costs little": tracking dropout and noise, decay rates in one room): the loss A - B
  must stay within ``MARGIN`` SR points: **reproduced** when the whole interval lies below ``MARGIN``, **refuted**
  when it lies above, else not separable at this n. The margin is this project's choice (the paper gives none):
  three times the paper's own 1.67-point dropout loss, rounded;
- ``close`` (Fig. 5's "variations across decay rates remain relatively minor" in one room): A - B within
  ``MARGIN`` either way: **reproduced** when the interval lies inside (-MARGIN, MARGIN), **refuted** when it lies
  wholly outside, else not separable at this n;
- ``trend`` (Fig. 5's downward trend with scale): run A's SR on one room against its SR at the most rooms, on
  different tasks, so unpaired: the two 95% task-bootstrap intervals (``metrics.task_interval``) apart.

A claim whose runs are not in the folder (a part not run, ``--only``) says so; nothing is guessed. The paper's
numbers are its tables (GPT-4o planner) and the sentences of its Section 4.4 for Fig. 5, whose image is not in
the paper's source.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from .metrics import cell, task_interval
from .paired import paired

MARGIN = 5.0


@dataclass(frozen=True)
class Claim:
    part: str
    text: str
    paper: str
    a: str
    b: str
    kind: str = "greater"  # greater, robust, close, trend
    rooms: str | None = None  # "1" or "2+": only the rows of that many rooms (Fig. 5)


_T2 = {"hitmem": "51.67", "dynamem": "35.00", "dovsg": "18.33", "conceptgraphs": "11.67", "delta": "3.33"}
CLAIMS = (
    *(Claim("table2", f"{a} > {b} (Table 2 ordering)", f"SR {_T2[a]} vs {_T2[b]}", a, b)
      for a, b in (("hitmem", "dynamem"), ("dynamem", "dovsg"), ("dovsg", "conceptgraphs"),
                   ("conceptgraphs", "delta"))),
    Claim("components", "the hierarchy helps (Table 3)", "51.67 vs 46.67", "full", "w/o hierarchical structure"),
    Claim("components", "decay helps (Table 3)", "51.67 vs 43.33", "full", "w/o decay"),
    Claim("components", "the retrieval strategy helps (Table 3)", "51.67 vs 31.67", "full",
          "w/o retrieval strategy and decay"),
    Claim("tracking", "class affinity helps (Table 4)", "51.67 vs 40.00", "full", "trajectory only"),
    Claim("tracking", "the agent's trajectory helps (Table 4)", "51.67 vs 46.67", "full", "affinity only"),
    Claim("tracking", "affinity alone beats the trajectory alone (Table 4)", "46.67 vs 40.00", "affinity only",
          "trajectory only"),
    Claim("tracking", "robust to 30% trajectory dropout (Table 4)", "51.67 vs 50.00", "full", "30% dropout",
          "robust"),
    Claim("tracking", "robust to a noisy trajectory (Table 4)", "51.67 vs 50.00", "full", "noisy (sigma 0.02)",
          "robust"),
    Claim("generalization", "HitMem > DynaMem on unseen scenes (Table 5)", "52.94 vs 41.18", "HitMem", "DynaMem"),
    Claim("generalization", "DynaMem > DovSG on unseen scenes (Table 5)", "41.18 vs 35.29", "DynaMem", "DovSG"),
    Claim("descriptions", "clear wording > medium (Table 6)", "GPT-4o 51.67 vs 41.67", "rule / clear",
          "rule / medium"),
    Claim("descriptions", "medium wording > vague (Table 6)", "GPT-4o 41.67 vs 28.33", "rule / medium",
          "rule / vague"),
    *(Claim("descriptions-heldout", f"clear > vague on wordings the planner was not written against, {a} (Table 6)",
            "GPT-4o 51.67 vs 28.33", "rule / clear", f"rule / vague ({a})") for a in ("author_a", "author_b")),
    Claim("decay-scale", "decay rates differ little in one room (Fig. 5)", "no numbers", "adaptive (0.1 / eta)",
          "lambda 0.3", "close", "1"),
    Claim("decay-scale", "a large lambda falls sharply at multi-room scale (Fig. 5)", "no numbers",
          "adaptive (0.1 / eta)", "lambda 0.3", rooms="2+"),
    Claim("decay-scale", "a smaller lambda helps at multi-room scale (Fig. 5)", "no numbers", "lambda 0.02",
          "lambda 0.1", rooms="2+"),
    Claim("decay-scale", "the scale-adaptive rate beats no decay at multi-room scale (Fig. 5)", "no numbers",
          "adaptive (0.1 / eta)", "no decay", rooms="2+"),
    Claim("decay-scale", "SR falls as the rooms grow (Fig. 5)", "no numbers", "adaptive (0.1 / eta)", "", "trend"),
)


def part_rows(root: Path) -> dict[str, list[dict]]:
    """Rows by run name in a part folder: a suite's variants (``suite.json``), else its run folders by name."""
    from .runner import read_rows
    from .suites import suite_rows

    if (root / "suite.json").exists():
        return suite_rows(root)[1]
    return {p.parent.name: read_rows(p, warn=lambda s: None) for p in sorted(root.glob("*/episodes.jsonl"))}


def _in_rooms(rows: list[dict], rooms: str | None) -> list[dict]:
    if rooms is None:
        return rows
    return [r for r in rows if (r.get("rooms") or 1) == 1] if rooms == "1" else \
        [r for r in rows if (r.get("rooms") or 1) >= 2]


def judge(claim: Claim, runs: dict[str, list[dict]]) -> tuple[str, str]:
    """(ours, verdict) for one claim from its part's rows by run name."""
    a = _in_rooms(runs.get(claim.a, []), claim.rooms)
    if claim.kind == "trend":
        counts = sorted({r.get("rooms") or 1 for r in a})
        if len(counts) < 2 or counts[0] != 1:
            return "one room count only", "not run"
        (s1, lo1, hi1) = task_interval(_in_rooms(a, "1"))
        (sn, lon, hin) = task_interval([r for r in a if r.get("rooms") == counts[-1]])
        ours = (f"1 room {s1:.1f} [{lo1:.0f}, {hi1:.0f}] vs {counts[-1]} rooms {sn:.1f} [{lon:.0f}, {hin:.0f}] "
                "(task bootstrap, unpaired)")
        return ours, "reproduced" if lo1 > hin else "refuted" if hi1 < lon else "not separable at this n"
    b = _in_rooms(runs.get(claim.b, []), claim.rooms)
    p = paired(claim.a, a, claim.b, b) if a and b else None
    if p is None:
        return "not run", "not run"
    d = p.diffs["SR"]
    ours = (f"{cell(a, 'SR').text()} vs {cell(b, 'SR').text()}; A - B {d.text()}, {p.a_only} / {p.b_only}, "
            f"McNemar p {p.p_mcnemar:.2g}, {p.keys} episodes")
    if claim.kind == "robust":
        verdict = "reproduced" if d.high < MARGIN else "refuted" if d.low > MARGIN else "not separable at this n"
    elif claim.kind == "close":
        verdict = "reproduced" if -MARGIN < d.low and d.high < MARGIN else \
            "refuted" if d.low > MARGIN or d.high < -MARGIN else "not separable at this n"
    elif not p.sr_separable:
        verdict = "not separable at this n"
    else:
        verdict = "reproduced" if d.value > 0 else "refuted"
    return ours, verdict


def row_commits(out: Path) -> str:
    """The commits that wrote a reproduction's rows (each configuration's ``config.json``), with how many of its
    configurations each wrote to: one commit is the honest case; more say the rows were resumed across code."""
    from .reproduce import STORE
    from .runner import read_config

    seen: dict[str, int] = {}
    for folder in sorted((Path(out) / STORE).glob("*/")):
        for c in read_config(folder).get("commits", ["unknown"]):
            seen[c] = seen.get(c, 0) + 1
    if not seen:
        return "no commit on record"
    return ", ".join(f"{c} ({n} configuration{'s' if n > 1 else ''})" for c, n in seen.items())


def claims_markdown(out: Path) -> str:
    """``claims.md`` for the reproduction folder ``out``: a table of the claims, then the probes' targets."""
    out = Path(out)
    cache: dict[str, dict[str, list[dict]]] = {}
    lines = ["# The paper's claims against this reproduction", "",
             "A: the first run named, B: the second; ours: SR (95% interval over seeds) of each, A - B with its 95% "
             "paired bootstrap interval over tasks, the episodes only A / only B solved and the exact McNemar p "
             f"(`bench.claims`: a robustness claim must keep the loss below {MARGIN:g} SR points, a \"differ little\" "
             f"claim the difference within {MARGIN:g} either way).", "",
             "| part | claim | A vs B | paper | ours | verdict |", "|---|---|---|---|---|---|"]
    counts: dict[str, int] = {}
    for c in CLAIMS:
        if c.part not in cache:
            cache[c.part] = part_rows(out / c.part) if (out / c.part).exists() else {}
        ours, verdict = judge(c, cache[c.part])
        counts[verdict] = counts.get(verdict, 0) + 1
        where = f"{c.a} vs {c.b}" if c.b else c.a
        rooms = f" ({c.rooms} room{'' if c.rooms == '1' else 's'})" if c.rooms else ""
        lines.append(f"| {c.part} | {c.text} | {where}{rooms} | {c.paper} | {ours} | **{verdict}** |")
    lines += ["", "Verdicts: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) + ".", "",
              "Rows written by the code at " + row_commits(out) + "."]
    probe = out / "probes" / "probe.json"
    if probe.exists():
        targets = json.loads(probe.read_text())["overall"]["targets"]
        lines += ["", "## The benchmark's properties (the probes, which read ground truth)", ""]
        lines += [f"- {'met' if t['met'] else 'not met' if t['met'] is False else 'n/a'}: {t['what']}: "
                  f"{t['value'] if t['value'] is None else round(t['value'], 1)} (target {t['op']} {t['bound']:g})"
                  for t in targets.values()]
    return "\n".join(lines) + "\n"


__all__ = ["CLAIMS", "Claim", "MARGIN", "claims_markdown", "judge", "part_rows", "row_commits"]
