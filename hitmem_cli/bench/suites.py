"""Ablation suites (``hitmem ablate``): YAML files under ``suites/`` naming variants of a method as config overrides.

A suite file::

    name: components
    title: "Component ablation (paper Table 3)"
    method: hitmem
    tasks: dyna            # any --tasks selector; --tasks on the command line replaces it
    group_by: rooms        # optional: the table's columns are this row field (decay-scale: rooms per scene)
    variants:
      - {name: full}
      - {name: w/o decay, set: {lambda_base: 0.0}}
      - {name: rule / vague, planner: rule, instructions: vague}
      - {name: llm / clear, planner: llm, needs: llm}   # skipped unless the LLM endpoint is configured
      - {name: DovSG, method: dovsg}   # a variant may run another method (the generalization suite compares three)
      - {name: rule / vague (author_a), instructions: vague, wordings: author_a}  # held-out wordings (bench.heldout)

Each variant runs as one ``hitmem run`` into ``OUT/<suite>/<variant slug>/`` (resumable); ``OUT/<suite>/suite.json``
records the suite and its folders, and the suite table (rows: variants) is rebuilt from the folders' rows alone,
here and by ``hitmem report``.
"""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ..errors import HitmemError
from ..outputs import write_atomic
from ..yamlio import read_yaml, validate_model
from .metrics import ALL_METRICS, Table, cell, n_notes

SUITE_ROOT = Path(__file__).resolve().parents[2] / "suites"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Variant(_Strict):
    name: str = Field(min_length=1)
    set: dict[str, Any] = Field(default_factory=dict, description="method parameter overrides (as --set)")
    planner: str = "rule"
    instructions: Literal["clear", "medium", "vague"] = "clear"
    noise: Literal["default", "none"] = "default"
    needs: Literal["llm"] | None = Field(None, description="skip unless this backend is configured")
    method: str | None = Field(None, description="the method this variant runs; the suite's method if absent")
    wordings: str | None = Field(None, description="an author of wordings/heldout/ (author_a): each task's "
                                                   "instruction at this level is that author's held-out wording")
    compare_to: str | None = Field(None, description="the variant this one is paired with, when not the suite's "
                                                     "(paired episodes share task, seed and level, or task and seed "
                                                     "when the two run different levels)")

    @property
    def slug(self) -> str:
        return re.sub(r"[^a-z0-9]+", "_", self.name.lower()).strip("_")

    def options(self) -> dict:
        return {"planner": self.planner, "noise": self.noise, "params": dict(self.set)}

    def method_of(self, suite: Suite) -> str:
        return self.method or suite.method


class Suite(_Strict):
    name: str
    title: str = ""
    method: str = "hitmem"
    tasks: str = "dyna"
    group_by: Literal["rooms", "category", "instruction_level"] | None = None
    variants: list[Variant] = Field(min_length=1)
    compare_to: str | None = Field(None, description="the variant the paired tables compare every other with "
                                                     "(overall and per group_by value); the first if absent")

    @model_validator(mode="after")
    def _known_reference(self) -> Suite:
        names = [v.name for v in self.variants]
        for where, ref in [("compare_to", self.compare_to)] + [(f"variants[{i}].compare_to", v.compare_to)
                                                               for i, v in enumerate(self.variants)]:
            if ref is not None and ref not in names:
                raise ValueError(f"{where}: '{ref}' is not a variant (one of {', '.join(names)})")
        return self

    @property
    def reference(self) -> str:
        return self.compare_to or self.variants[0].name

    def reference_of(self, name: str) -> str:
        """The variant ``name`` is paired with: its own ``compare_to``, else the suite's reference."""
        v = next((v for v in self.variants if v.name == name), None)
        return (v.compare_to if v is not None else None) or self.reference


def suite_names() -> list[str]:
    return sorted(p.stem for p in SUITE_ROOT.glob("*.yaml"))


def load_suite(name_or_path: str) -> Suite:
    """A suite by name (``suites/<name>.yaml``) or by path; one-line errors naming the file and field."""
    p = Path(name_or_path)
    if not (p.suffix in (".yaml", ".yml") and p.exists()):
        p = SUITE_ROOT / f"{name_or_path}.yaml"
        if not p.exists():
            from ..vocabulary import suggest

            raise HitmemError(f"Unknown suite '{name_or_path}'.{suggest(name_or_path, suite_names())} "
                              f"Known: {', '.join(suite_names())}")
    suite = validate_model(Suite, read_yaml(p, HitmemError), str(p), HitmemError, "suite")
    slugs = [v.slug for v in suite.variants]
    dup = next((s for s in slugs if slugs.count(s) > 1), None)
    if dup:
        raise HitmemError(f"{p}: variants: two variants share the folder name '{dup}'")
    _check_methods(suite, p)
    _check_wordings(suite, p)
    return suite


def _check_wordings(suite: Suite, path: Path) -> None:
    from .heldout import authors

    for i, v in enumerate(suite.variants):
        if v.wordings is not None and v.wordings not in authors():
            raise HitmemError(f"{path}: variants[{i}].wordings: no author '{v.wordings}' in wordings/heldout/ "
                              f"(known: {', '.join(authors())})")


def _check_methods(suite: Suite, path: Path) -> None:
    """Every method the suite names is registered (or a "module:Class" path), checked before anything runs."""
    from .methods import method_episode

    fields = [("method", suite.method)] + [(f"variants[{i}].method", v.method) for i, v in enumerate(suite.variants)
                                           if v.method is not None]
    for field, name in fields:
        try:
            method_episode(name)
        except HitmemError as e:
            raise HitmemError(f"{path}: {field}: {e}") from None


def _available(v: Variant) -> bool:
    from ..planning.llm import llm_configured

    return v.needs != "llm" or llm_configured()


def checked_variants(suite: Suite, progress=print, where: str = "") -> list[Variant]:
    """The variants that can run here (an LLM variant needs its endpoint: the others are said to be skipped, after
    ``where``), each checked (planner, method, parameters) before anything runs."""
    from .runner import check_method_options, check_planner

    variants = [v for v in suite.variants if _available(v)]
    for v in suite.variants:
        if not _available(v):
            progress(f"skipping {where}'{v.name}': set HITMEM_LLM_BASE_URL and HITMEM_LLM_MODEL to run it")
    for v in variants:
        check_planner(v.planner)
        check_method_options(v.method_of(suite), v.options())
    return variants


def variant_tasks(v: Variant, tasks: list) -> list:
    """``tasks`` as variant ``v`` runs them: with its held-out ``wordings`` at its level when it names an author."""
    if v.wordings is None:
        return list(tasks)
    from .heldout import with_wordings

    try:
        return with_wordings(tasks, v.wordings, v.instructions)
    except HitmemError as e:
        raise HitmemError(f"{v.name}: {e}") from None


def write_suite_record(root: Path, suite: Suite, tasks: str, seeds: int, variants: list[Variant]) -> None:
    """``root/suite.json``: the suite, its task selector and seeds, and each variant's folder."""
    record = {"suite": suite.model_dump(), "tasks": tasks, "seeds": seeds,
              "variants": [{"name": v.name, "folder": v.slug} for v in variants]}
    write_atomic(root / "suite.json", json.dumps(record, indent=2))


def write_suite_table(root: Path) -> str:
    """``root/table.md`` from the variants' rows; returns it."""
    table = suite_table(root).markdown(with_title=True)
    write_atomic(root / "table.md", table)
    return table


def run_suite(suite: Suite, out: Path, *, tasks: str | None = None, seeds: int = 1, workers: int = 1,
              resume: bool = False, overwrite: bool = False, progress=print, executor: str = "auto",
              address: str | None = None) -> str:
    """Run every available variant; returns the suite table (markdown)."""
    from ..agent.cache import make_room
    from .runner import load_tasks, run

    variants = checked_variants(suite, progress)
    tasks = suite.tasks if tasks is None else tasks  # an empty --tasks selects nothing, as in ``hitmem run``
    selected = load_tasks(tasks)
    root = Path(out) / suite.name
    root.mkdir(parents=True, exist_ok=True)
    write_suite_record(root, suite, tasks, seeds, variants)
    make_room(((noise_key(v.options()), v.slug, [t.id for t in variant_tasks(v, selected)]) for v in variants),
              seeds, progress)
    for i, v in enumerate(variants, 1):
        progress(f"--- [{i}/{len(variants)}] {v.name} -> {root / v.slug}")
        run(v.method_of(suite), variant_tasks(v, selected), root / v.slug, seeds=seeds, levels=(v.instructions,),
            overwrite=overwrite, resume=resume, workers=workers, executor=executor, address=address,
            progress=progress, options=v.options())
    return write_suite_table(root)


def noise_key(options: dict) -> str:
    """A run's perception noise with its overrides resolved (what its pre-explorations depend on), as a key."""
    from ..agent import noise_config

    noise = noise_config(options.get("noise", "default"), dict(options.get("params") or {}))
    return json.dumps(dataclasses.asdict(noise), sort_keys=True)


def suite_rows(root: Path) -> tuple[Suite, dict[str, list[dict]]]:
    """The suite recorded in ``root/suite.json`` and each variant's rows (empty when not run yet)."""
    from .runner import read_rows

    where = Path(root) / "suite.json"
    try:
        record = json.loads(where.read_text(errors="replace"))
        suite = Suite.model_validate(record["suite"])
        folders = {v["name"]: Path(root) / v["folder"] / "episodes.jsonl" for v in record["variants"]}
    except (ValueError, KeyError, TypeError):  # ValueError: bad JSON or a suite that does not validate
        raise HitmemError(f"{where}: suite: not a suite record written by hitmem ablate") from None
    return suite, {name: read_rows(p, warn=lambda s: None) if p.exists() else [] for name, p in folders.items()}


def suite_table(root: Path) -> Table:
    """The suite's table from its folders' episodes.jsonl alone: one row per variant; columns SR / SPL / GCR
    overall, or SR per group (``group_by``) when the suite has one."""
    suite, rows_by = suite_rows(root)
    g = suite.group_by
    groups = sorted({r[g] for rows in rows_by.values() for r in rows if g in r}) if g else []
    header = ["Variant"] + ([f"{g} {x} SR" for x in groups] if g else [*ALL_METRICS, "episodes"])
    body, counts = [], {}
    for name, rows in rows_by.items():
        if g:
            cells = [cell([r for r in rows if r.get(g) == x], "SR") for x in groups]
            body.append([name, *(c.text() if c.episodes else "-" for c in cells)])
            counts[name] = [(f"{g} {x}", c) for x, c in zip(groups, cells, strict=True)]
        else:
            body.append([name, *(cell(rows, m).text() if rows else "-" for m in ALL_METRICS), str(len(rows))])
            counts[name] = [("all", cell(rows, "SR"))]
    return Table(suite.title or suite.name, header, body, n_notes(counts))
