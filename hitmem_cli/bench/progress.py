"""What a run shows while it works: a live bar on a terminal, a plain line per episode elsewhere (CI logs).

Two halves. :func:`phase` is the hook the episode code calls wherever it is ("pre-exploration", "execution"):
in the process that shows the run it goes straight to the display; in a pool worker it goes over a queue that the
pool's loop drains (``executors.PoolExecutor``), so the bar says what each worker is doing from the first
second, before any episode has finished. :class:`RunDisplay` is the display: on a terminal a rich progress bar
(the phase of each running episode, episodes done / total, running SR, ETA), with every finished episode's line
printed above it; elsewhere the same episode lines and the main process's phases ("starting 2 workers"), no bar.
It is a callable (a line) so that code taking ``progress=print`` takes it too. Imports nothing of hitmem; rich
only for the live bar.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable

_sink: Callable[[int, str], None] | None = None
_label = ""


def set_sink(sink: Callable[[int, str], None] | None) -> None:
    """Where :func:`phase` goes in this process: ``sink(pid, text)``, or nowhere (None)."""
    global _sink
    _sink = sink


def set_episode(label: str) -> None:
    """The episode this process works on now ("kitchen_1_t1 s0 clear"), put before its phases."""
    global _label
    _label = label


def phase(text: str) -> None:
    """Say what this process is doing now; costs nothing when nobody listens."""
    forward(os.getpid(), f"{_label}: {text}" if _label else text)


def forward(pid: int, text: str) -> None:
    """Hand process ``pid``'s phase to this process's sink (the pool's loop forwards its workers' phases)."""
    if _sink is not None:
        try:
            _sink(pid, text)
        except Exception:  # noqa: BLE001 - a display must never break an episode (a closed queue at shutdown)
            pass


class RunDisplay:
    """The display of one command's runs (module docstring). ``live`` None: a bar when stdout is a terminal."""

    def __init__(self, echo: Callable[[str], None] = print, live: bool | None = None, console=None):
        self.echo = echo
        self.live = sys.stdout.isatty() if live is None and console is None else bool(live or console)
        self._console = console
        self._progress = self._bar = None
        self._phases: dict[int, str] = {}
        self._main_phase = ""
        self.stats = (0, 0, 0, None)  # done, total, successes, ETA in seconds
        set_sink(self._on_phase)

    # ---- the callable: one line -----------------------------------------------------------------------------

    def __call__(self, text: str) -> None:
        if self._progress is not None:
            self._progress.console.print(text, markup=False, highlight=False, soft_wrap=True)
        else:
            self.echo(text)

    # ---- phases ---------------------------------------------------------------------------------------------

    def phase(self, text: str) -> None:
        """A phase of the main process ("starting 2 workers and the text encoder"); a plain line off a terminal."""
        self._main_phase = text
        self._phases.clear()
        if self.live:
            self._start()
            self._refresh()
        else:
            self.echo(f"... {text}")

    def _on_phase(self, pid: int, text: str) -> None:
        self._phases[pid] = text  # shown on the bar only: a log gets the episode lines, not every phase
        if self.live:
            self._start()
            self._refresh()

    def finished(self, label: str) -> None:
        """The episode ``label`` has its row: its phase leaves the bar."""
        self._phases = {pid: t for pid, t in self._phases.items() if not t.startswith(label + ":")}

    # ---- progress -------------------------------------------------------------------------------------------

    def update(self, done: int, total: int, ok: int, eta_s: float | None) -> None:
        """Episodes done of total, successes among them, the estimated seconds left."""
        self.stats = (done, total, ok, eta_s)
        if self.live:
            self._start()
            self._refresh()

    def _start(self) -> None:
        if self._progress is not None:
            return
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        console = self._console or Console()
        self._progress = Progress(TextColumn("{task.fields[sr]}"), BarColumn(bar_width=16), MofNCompleteColumn(),
                                  TextColumn("{task.fields[eta]}"), TimeElapsedColumn(),
                                  TextColumn("{task.description}"), console=console, transient=False,
                                  refresh_per_second=4)
        self._bar = self._progress.add_task("", total=None, sr="SR  -  ", eta="ETA -")
        self._progress.start()

    def _refresh(self) -> None:
        done, total, ok, eta = self.stats
        doing = "done" if total and done == total else " | ".join(sorted(set(self._phases.values()))) or \
            self._main_phase
        width = max(20, self._progress.console.width - 52)  # what the other columns leave
        self._progress.update(self._bar, completed=done, total=total or None,
                              description=doing if len(doing) <= width else doing[: width - 1] + "~",
                              sr=f"SR {100 * ok / done:5.1f}%" if done else "SR   -  ",
                              eta="ETA -" if eta is None else f"ETA {_clock(eta)}")

    def close(self) -> None:
        """Stop the bar (its last state stays on screen) and stop listening to phases."""
        if self._progress is not None:
            self._progress.stop()
            self._progress = None
        set_sink(None)

    def __enter__(self) -> RunDisplay:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _clock(seconds: float) -> str:
    return f"{int(seconds // 60)}m{int(seconds % 60):02d}s"


def episode_label(task: str, seed: int, level: str) -> str:
    return f"{task} s{seed} {level}"


class Ticker:
    """Counts a run's finished episodes: one line each (n/N, verdict, steps, running SR, ETA) and the bar."""

    def __init__(self, total: int, resumed: int, progress: Callable[[str], None]):
        self.total, self.n, self.progress = total, resumed, progress
        self.ok = 0
        self.fresh = 0
        self.t0 = time.perf_counter()
        if resumed:
            progress(f"resuming: {resumed} of {total} episodes already done")
        self._update(None)

    def _update(self, eta: float | None) -> None:
        update = getattr(self.progress, "update", None)
        if update is not None:
            update(self.n, self.total, self.ok, eta)

    def count(self, row: dict) -> None:
        self.ok += bool(row["success"])
        self._update(None)

    def done(self, row: dict) -> None:
        self.n += 1
        self.fresh += 1
        self.ok += bool(row["success"])
        el = time.perf_counter() - self.t0
        eta = el / self.fresh * (self.total - self.n)
        verdict = "ok  " if row["success"] else ("ERR " if row["error"] else "fail")
        finished = getattr(self.progress, "finished", None)
        if finished is not None:
            finished(episode_label(row["task"], row["seed"], row["instruction_level"]))
        self.progress(f"[{self.n}/{self.total}] {verdict} {row['task']:<22} seed {row['seed']} "
                      f"{row['instruction_level']:<6} steps {row['steps']:>4} (expert {row['expert_steps']}) "
                      f"spl {row['spl']:.2f} | SR {100 * self.ok / self.n:.1f}% ETA {_clock(eta)}"
                      + (f" | {row['failure']}" if not row["success"] else ""))
        self._update(eta)


__all__ = ["RunDisplay", "Ticker", "episode_label", "forward", "phase", "set_episode", "set_sink"]
