"""``hitmem reproduce``: every suite of the paper this project has, in one resumable command, each episode run once.

The parts (``--only``, in this order): ``table2`` (the five memory methods, paper Table 2), the ablation suites of
``suites/`` (``components``: Table 3, ``tracking``: Table 4, ``generalization``: Table 5, ``descriptions`` and
``descriptions-heldout``: Table 6, ``decay-scale``: Fig. 5) and ``probes`` (the three ground-truth probes of
``hitmem tasks probe`` on Table 2's tasks). Each part is a list of runs: a method with its options (planner,
noise, ``--set`` parameters), one instruction level, the wordings, and a task selector.

Row sharing. An episode is fully determined by its method, its options, its wording and its (task, seed, level)
key (``bench.runner``). Two runs whose method, planner, perception noise (``agent.noise_config``: the noise
overrides resolved), parameters without the overrides that change nothing (``MemoryMethod.canonical_params``:
Fig. 5's ``lambda_base: 0.1`` is HitMem's default), level and wordings are equal are therefore the same episodes
on the tasks they share: Table 2's HitMem rows are Table 3's and Table 4's ``full``, Table 6's ``rule / clear``,
Table 5's HitMem rows and Fig. 5's adaptive rate on the room tasks. Each distinct configuration runs once, over
the union of the tasks its runs ask for, into ``DIR/.episodes/<method>-<level>-<digest>/`` (a plain resumable
run folder, which only grows: a narrower ``--only`` or ``--tasks`` later keeps the tasks it has); every run of
every part is then written from those rows into the folder ``hitmem run`` or ``hitmem ablate`` would have made
(``DIR/table2/<method>/``, ``DIR/<suite>/<variant>/`` with its ``suite.json``, ``DIR/probes/<probe>/`` with
``probe.json``), its ``config.json`` naming the shared folder, so ``hitmem report`` reads them as it reads any
other. Hidden folders are never runs to ``hitmem report``.

One display for the whole reproduction: episodes done of all (the distinct episodes), successes, one ETA from the
rate of this invocation's episodes; a line per episode naming its configuration; after each configuration, each
run it fed with its SR so far. ``resume`` keeps every finished episode after a kill (each configuration's folder
resumes as ``hitmem run --resume`` does) and rewrites the part folders from the rows. The configurations run one
after another in one executor session (``Executor.session``): a pool's worker processes or a local Ray start once,
and keep their scenes and the text encoder from one configuration to the next.

The exploration cache must hold the run's pre-explorations (one per perception noise, task and seed: 516 at 3
seeds with the default noise, which 23 of the 26 configurations share, and one other noise's 216 at a time): the
configurations visit the tasks in the same order, so a smaller cache evicts each entry just before the next
configuration asks for it, and every configuration explores again (the reference run's configurations 2-6
did, under the default 4 GB). Unless ``HITMEM_CACHE_MAX_GB`` is set, the cap is raised for this run to
``agent.cache.ENTRY_MB`` per pre-exploration (within half the free disk), and said so
(``agent.cache.make_room``); an explicit cap below that gets a warning.

At the end: ``DIR/report/`` (``hitmem report`` over the part folders) and ``DIR/report/claims.md``
(``bench.claims``): a line per claim of the paper with its numbers, ours with intervals, and a verdict.
``report_so_far`` writes the same from the runs that are done, for a reproduction still running or killed
(``--report-only``): a claim whose runs are not all there says "not run".
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from ..errors import HitmemError
from ..outputs import write_atomic
from .progress import _clock
from .spec import TaskSpec

SUITE_PARTS = ("components", "tracking", "generalization", "descriptions", "descriptions-heldout", "decay-scale")
PARTS = ("table2", *SUITE_PARTS, "probes")
STORE = ".episodes"


@dataclass(frozen=True)
class Job:
    """One run of a part: its folder (relative to DIR), what it runs and on which tasks."""

    part: str
    name: str  # the method (table2, probes) or the variant's name
    folder: str
    method: str
    options: dict
    level: str
    wordings: str | None
    tasks: tuple[TaskSpec, ...]

    def identity(self) -> dict:
        """What decides its episodes (module docstring): equal identities, equal rows on shared keys."""
        from ..agent import noise_config
        from .methods import MemoryMethodEpisode, method_episode

        params = dict(self.options.get("params") or {})
        noise = noise_config(self.options.get("noise", "default"), params)  # pops the noise overrides
        fn = method_episode(self.method)
        if isinstance(fn, MemoryMethodEpisode):
            params = fn.method_class().canonical_params(params)
        return {"method": self.method, "planner": self.options.get("planner", "rule"),
                "noise": dataclasses.asdict(noise), "params": dict(sorted(params.items())), "level": self.level,
                "wordings": self.wordings}

    def store_name(self) -> str:
        digest = hashlib.sha256(json.dumps(self.identity(), sort_keys=True).encode()).hexdigest()[:10]
        return f"{self.method}-{self.level}-{digest}"


def parse_only(text: str | None) -> tuple[str, ...]:
    """``--only``: a comma list of parts (every part when absent), in the module's order; one-line errors."""
    if not text:
        return PARTS
    asked = [s.strip() for s in text.split(",") if s.strip()]
    bad = next((s for s in asked if s not in PARTS), None)
    if bad is not None or not asked:
        from ..vocabulary import suggest

        raise HitmemError(f"--only: unknown part '{bad or text}'.{suggest(bad or text, list(PARTS))} "
                          f"Known: {', '.join(PARTS)}")
    return tuple(p for p in PARTS if p in asked)


def plan(parts: tuple[str, ...], tasks: str | None = None, progress=print) -> tuple[list[Job], dict]:
    """Every run of ``parts`` (their checks first: unknown methods, planners, parameters, wordings fail here in
    one line), and the suites they come from by part name. ``tasks`` replaces every part's task selector."""
    from .methods import MEMORY_METHODS
    from .probes import PROBES
    from .runner import load_tasks
    from .suites import checked_variants, load_suite, variant_tasks

    loaded: dict[str, list[TaskSpec]] = {}

    def tasks_of(selector: str) -> tuple[TaskSpec, ...]:
        selector = selector if tasks is None else tasks
        if selector not in loaded:
            loaded[selector] = load_tasks(selector)
        return tuple(loaded[selector])

    jobs, suites = [], {}
    default = {"planner": "rule", "noise": "default", "params": {}}
    for part in parts:
        if part == "table2":
            jobs += [Job(part, m, f"table2/{m}", m, default, "clear", None, tasks_of("dyna")) for m in MEMORY_METHODS]
        elif part == "probes":
            jobs += [Job(part, p, f"probes/{p}", p, {"noise": "default"}, "clear", None, tasks_of("dyna"))
                     for p in PROBES]
        else:
            suite = suites[part] = load_suite(part)
            for v in checked_variants(suite, progress, where=f"{part} "):
                try:
                    these = tuple(variant_tasks(v, tasks_of(suite.tasks)))
                except HitmemError as e:
                    raise HitmemError(f"{part}: {e}") from None
                jobs.append(Job(part, v.name, f"{part}/{v.slug}", v.method_of(suite), v.options(), v.instructions,
                                v.wordings, these))
    return jobs, suites


def shared_runs(jobs: list[Job]) -> dict[str, list[Job]]:
    """The jobs by the configuration folder that runs their episodes, in the order of first appearance."""
    out: dict[str, list[Job]] = {}
    for j in jobs:
        out.setdefault(j.store_name(), []).append(j)
    return out


def _union(jobs: list[Job]) -> list[TaskSpec]:
    """The tasks of jobs of one configuration, by id (a task id is the same task in all of them: the same wording
    is part of the configuration)."""
    return sorted({t.id: t for j in jobs for t in j.tasks}.values(), key=lambda t: t.id)


class _Overall:
    """The one display of a reproduction: each configuration's run reports into it (``bench.progress.Ticker``'s
    calls), offset by the episodes of the configurations before it."""

    def __init__(self, display, total: int):
        self.display, self.total = display, total
        self.base_done = self.base_ok = 0
        self.fresh, self.t0, self.tag = 0, time.perf_counter(), ""
        self._last = (0, 0)

    def start(self, tag: str) -> None:
        self.tag = tag

    def end(self) -> None:
        done, ok = self._last
        self.base_done, self.base_ok, self._last = self.base_done + done, self.base_ok + ok, (0, 0)

    def status(self) -> str:
        """Where the whole reproduction stands, for a log (the bar says it on a terminal)."""
        left = self.total - self.base_done
        eta = f", ETA {_clock((time.perf_counter() - self.t0) / self.fresh * left)}" if self.fresh and left else ""
        return f"[reproduce] {self.base_done} of {self.total} episodes done{eta}"

    def __call__(self, line: str) -> None:
        self.display(f"{self.tag} {line}" if line.startswith("[") else line)

    def phase(self, text: str) -> None:
        getattr(self.display, "phase", self.display)(text)

    def finished(self, label: str) -> None:
        self.fresh += 1
        getattr(self.display, "finished", lambda s: None)(label)

    def update(self, done: int, total: int, ok: int, eta_s: float | None) -> None:
        self._last = (done, ok)
        n = self.base_done + done
        eta = None if not self.fresh else (time.perf_counter() - self.t0) / self.fresh * (self.total - n)
        update = getattr(self.display, "update", None)
        if update is not None:
            update(n, self.total, self.base_ok + ok, eta)


def plan_lines(out: Path, jobs: list[Job], seeds: int) -> list[str]:
    """What a reproduction would run (``--dry-run``): each configuration, the runs it feeds, its episodes and
    how many of them ``out`` already holds."""
    from .runner import episode_key, read_rows

    lines = []
    total = kept = 0
    for name, js in shared_runs(jobs).items():
        wanted = {(t.id, s, js[0].level) for t in _union(js) for s in range(seeds)}
        path = Path(out) / STORE / name / "episodes.jsonl"
        have = len(wanted & {episode_key(r) for r in read_rows(path, warn=lambda s: None)}) if path.exists() else 0
        total, kept = total + len(wanted), kept + have
        lines.append(f"{name}: {len(wanted)} episodes ({have} done) for {', '.join(j.folder for j in js)}")
    asked = sum(len(j.tasks) for j in jobs) * seeds
    lines.append(f"{len(jobs)} runs asking for {asked} episodes: {total} distinct in {len(lines)} configurations, "
                 f"{kept} of them done, {total - kept} to run")
    return lines


def reproduce(out: Path, *, parts: tuple[str, ...] = PARTS, tasks: str | None = None, seeds: int = 3,
              workers: int = 1, executor: str = "auto", address: str | None = None, resume: bool = False,
              overwrite: bool = False, progress=print) -> list[Path]:
    """Run ``parts`` into ``out`` (module docstring); returns the report's files, claims.md first."""
    from .executors import make_executor
    from .runner import read_rows, run

    out = Path(out)
    runs_on = make_executor(executor, workers, address)  # an unusable executor fails before anything runs
    jobs, suites = plan(parts, tasks, progress)
    groups = shared_runs(jobs)
    store = out / STORE
    existing = [g for g in groups if (store / g / "episodes.jsonl").exists()]
    if existing and not (resume or overwrite):
        raise HitmemError(f"{out}: a reproduction is there ({len(existing)} configurations with episodes); pass "
                          "--resume to keep its episodes or --overwrite to run them again")
    tasks_of = {name: sorted(_union(js) + (_kept_tasks(store / name, js) if resume else []), key=lambda t: t.id)
                for name, js in groups.items()}
    total = sum(len(ts) * seeds for ts in tasks_of.values())
    shared = (sum(len(j.tasks) for j in jobs) - sum(len(_union(js)) for js in groups.values())) * seeds
    progress(f"reproduce: {len(jobs)} runs of {', '.join(parts)}; {len(groups)} distinct configurations, {total} "
             f"episodes ({shared} more are shared between runs, run once) -> {out}")
    cache_room(jobs, seeds, progress)
    display = _Overall(progress, total)
    with runs_on.session():  # one pool (or Ray) for every configuration: their workers keep scenes and encoder
        for k, (name, js) in enumerate(groups.items(), 1):
            display.start(f"({k}/{len(groups)} {js[0].method} {js[0].level})")
            progress(f"--- [{k}/{len(groups)}] {name}: " + ", ".join(j.folder for j in js))
            rows, _ = run(js[0].method, tasks_of[name], store / name, seeds=seeds, levels=(js[0].level,),
                          overwrite=overwrite, resume=resume, workers=workers, executor=runs_on,
                          progress=display, options=js[0].options)
            display.end()
            for j in js:
                mine = _write_view(out, j, rows, seeds, store / name)
                ok = sum(r["success"] for r in mine)
                progress(f"    {j.folder}: SR {100 * ok / max(1, len(mine)):.1f} ({len(mine)} episodes)")
            progress(display.status())
    for part, suite in suites.items():
        _write_suite(out, part, suite, [j for j in jobs if j.part == part], tasks, seeds)
    if "probes" in parts:
        _write_probes(out / "probes", [j for j in jobs if j.part == "probes"],
                      {j.name: read_rows(out / j.folder / "episodes.jsonl") for j in jobs if j.part == "probes"},
                      seeds, progress)
    return write_report(out, parts)


def cache_room(jobs: list[Job], seeds: int, progress=print) -> float | None:
    """Room in the exploration cache for what the configurations ask for again (``agent.cache.make_room``)."""
    from ..agent.cache import make_room
    from .suites import noise_key

    return make_room(((noise_key(j.options), j.store_name(), [t.id for t in j.tasks]) for j in jobs), seeds, progress)


def _kept_tasks(folder: Path, jobs: list[Job]) -> list[TaskSpec]:
    """The tasks a configuration's folder holds that none of ``jobs`` asks for (a narrower ``--only`` or ``--tasks``
    than the run before): they stay in the run, so that resuming never drops their rows (the runner keeps only the
    rows of the tasks it is given)."""
    from .runner import load_tasks, read_config

    asked = {t.id for j in jobs for t in j.tasks}
    extra = sorted(set(read_config(folder).get("tasks") or ()) - asked)
    if not extra:
        return []
    kept = load_tasks(",".join(extra))
    if jobs[0].wordings is not None:
        from .heldout import with_wordings

        kept = with_wordings(kept, jobs[0].wordings, jobs[0].level)
    return kept


def _write_view(out: Path, job: Job, rows: list[dict], seeds: int, source: Path) -> list[dict]:
    """The folder ``hitmem run`` would have made for ``job``, from its configuration's rows (key order kept)."""
    from .metrics import write_summary
    from .runner import _config, _write_rows, read_config

    ids = {t.id for t in job.tasks}
    mine = [r for r in rows if r["task"] in ids]
    folder = out / job.folder
    folder.mkdir(parents=True, exist_ok=True)
    config = _config(job.method, list(job.tasks), seeds, (job.level,), job.options)
    write_atomic(folder / "config.json", json.dumps({**config, "command": sys.argv,
                                                     "commits": read_config(source).get("commits", ["unknown"]),
                                                     "rows_from": str(source.relative_to(out))}, indent=2))
    _write_rows(folder / "episodes.jsonl", mine)
    write_summary(mine, folder)
    return mine


def _write_suite(out: Path, part: str, suite, jobs: list[Job], tasks: str | None, seeds: int) -> None:
    """``suite.json`` and the suite table, as ``hitmem ablate`` writes them."""
    from .suites import write_suite_record, write_suite_table

    ran = {j.name for j in jobs}
    write_suite_record(out / part, suite, suite.tasks if tasks is None else tasks, seeds,
                       [v for v in suite.variants if v.name in ran])
    write_suite_table(out / part)


def _write_probes(root: Path, jobs: list[Job], rows: dict[str, list[dict]], seeds: int, progress) -> None:
    """``probe.json`` and ``probe.txt``, as ``hitmem tasks probe`` writes them."""
    from ..tasks_cmd import probe_summary, write_probe_summary

    write_probe_summary(root, probe_summary(list(jobs[0].tasks), rows, seeds=seeds, noise="default",
                                            progress=progress))


def report_so_far(out: Path, parts: tuple[str, ...] = PARTS, tasks: str | None = None, seeds: int = 3,
                  progress=print) -> list[Path]:
    """The report of the runs of ``parts`` whose episodes are all in ``out`` (a suite's record names only those);
    runs nothing. Returns the report's files, claims.md first."""
    from .runner import read_rows

    out = Path(out)
    jobs, suites = plan(parts, tasks, progress)
    done_parts = []
    for part in parts:
        mine = [j for j in jobs if j.part == part]
        rows = {j.name: read_rows(out / j.folder / "episodes.jsonl") if (out / j.folder / "episodes.jsonl").exists()
                else [] for j in mine}
        done = [j for j in mine if len({(r["task"], r["seed"]) for r in rows[j.name]}) >= len(j.tasks) * seeds]
        progress(f"{part}: {len(done)} of {len(mine)} runs done")
        if not done:
            continue
        if part in suites:
            _write_suite(out, part, suites[part], done, tasks, seeds)
        elif part == "probes" and len(done) == len(mine):
            _write_probes(out / "probes", done, rows, seeds, progress)
        done_parts.append(part)
    return write_report(out, tuple(done_parts))


def write_report(out: Path, parts: tuple[str, ...]) -> list[Path]:
    """``hitmem report`` over the part folders into ``out/report``, and ``claims.md`` there; claims.md first."""
    from ..report import report
    from .claims import claims_markdown

    folders = [out / p for p in parts if (out / p).exists()]
    files = report(folders, out / "report")
    claims = out / "report" / "claims.md"
    write_atomic(claims, claims_markdown(out))
    return [claims, *files]


__all__ = ["PARTS", "Job", "parse_only", "plan", "plan_lines", "report_so_far", "reproduce", "shared_runs",
           "write_report"]
