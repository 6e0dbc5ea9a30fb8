"""Where a run's episodes execute: in this process, on a local process pool, or on Ray.

An executor runs a picklable top-level function over a list of argument tuples and yields the results as they
finish, in no particular order: the runner writes rows in key order, so neither the executor nor the number of
workers changes a run's output, and neither belongs in its config (``--resume`` works across executors). Every
worker runs the native libraries on one thread (``worker_init``). The function is expected to turn its own
exceptions into results (the runner's ``_episode`` makes error rows); a worker that dies (a segfault, the OOM
killer, a lost Ray node) ends the run with a one-line HitmemError naming the executor, raised after the results
that had finished were yielded, so nothing the runner wrote is lost and ``--resume`` runs the rest. Ray is an
optional extra (``pip install 'hitmem_cli[ray]'``), imported only when asked for. Imports nothing of hitmem but
its errors.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Callable, Iterator
from multiprocessing.managers import BaseManager

from ..errors import HitmemError

NAMES = ("serial", "pool", "ray")
_ALIASES = {"local": "pool"}
# One thread for OpenMP, BLAS and torch; Mesa's llvmpipe rasterizes in the calling thread at 0 (its default is a
# thread per core): measured on the 2-core machine, the kitchen's depth + segmentation frame took 5.6-6.1 ms with 0
# and 8.2-9.5 ms with 1 or 2 threads, with the same pixels
_THREAD_ENV = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "LP_NUM_THREADS": "0"}
_RAY_OBJECT_STORE_BYTES = 200 * 2**20  # rows are a few kB; Ray's default (30% of RAM) would crowd the episodes


def default_workers() -> int:
    """What ``--workers 0`` (the default) means: the core count, at most 8."""
    return min(os.cpu_count() or 1, 8)


def exit_with_parent() -> None:
    """End this process when its parent dies: a parent killed by SIGKILL (or the OOM killer) cannot stop its pool
    workers or the encoder service, which would otherwise wait forever. A daemon thread polls ``os.getppid``."""
    import threading
    import time

    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()


def service_init() -> None:
    """The encoder service's start: ``worker_init`` and ``exit_with_parent``."""
    worker_init()
    exit_with_parent()


def pool_worker_init(encoder=None, phases=None) -> None:
    """A pool worker's start: ``service_init``, then the run's shared encoder (a proxy to the encoder service) as
    this process's ``get_encoder``, so the worker never loads torch; ``phases``: a queue for what the worker is
    doing (``progress.phase``), which the pool's loop hands to the run's display."""
    service_init()
    if phases is not None:
        from .progress import set_sink

        set_sink(lambda pid, text: phases.put_nowait((pid, text)))
    if encoder is not None:
        from ..perception.embeddings import RemoteEncoder, use_encoder

        use_encoder(RemoteEncoder(encoder))


def _service_encoder():
    import threading

    from ..perception.embeddings import MiniLMEncoder

    encoder = MiniLMEncoder()
    # load while the pool's workers start and import: their first encode waits for it anyway (measured on the
    # 2-core machine: 6.3 s to load, 1.6 s for a worker's imports)
    threading.Thread(target=encoder.load, name="encoder-load", daemon=True).start()
    return _SerialEncoder(encoder)


class _SerialEncoder:
    """The encoder service's object: one ``encode`` at a time (the manager serves each worker on a thread)."""

    def __init__(self, encoder):
        import threading

        self._encoder, self._lock = encoder, threading.Lock()

    def encode(self, texts: list[str]):
        with self._lock:
            return self._encoder.encode(texts)


class EncoderService(BaseManager):
    """A manager process holding the one MiniLM of a pool run (loaded as soon as the service starts)."""


EncoderService.register("Encoder", callable=_service_encoder, exposed=("encode",))


def start_encoder_service(ctx) -> tuple[EncoderService, object]:
    """Start the service in a ``ctx`` process (one thread for the native libraries, as workers); returns it and a
    proxy to its encoder (picklable: workers get it as an initializer argument). ``service.shutdown()`` ends it."""
    # at shutdown the service has nothing left to do, but its interpreter (torch loaded) takes over a second to
    # exit, which the manager would wait out: terminate it after 0.1 s (the parameter is Python >= 3.11's)
    quick = {"shutdown_timeout": 0.1} if sys.version_info >= (3, 11) else {}
    service = EncoderService(ctx=ctx, **quick)
    service.start(initializer=service_init)
    return service, service.Encoder()


def worker_init() -> None:
    """One thread per worker for the native libraries (open3d's ICP, BLAS, torch, llvmpipe): N workers on N cores with
    their own thread pools oversubscribe the machine (measured: kitchen_2 memory update 17.6 ms with one OpenMP
    thread vs 37.6 ms with two, on the 2-core machine under load). Set before any of them is imported; the CLI's
    own process calls it too (``cli.main``), so a serial run and ``hitmem explore`` time what a worker does."""
    for var, value in _THREAD_ENV.items():
        os.environ.setdefault(var, value)


class Executor:
    """Runs ``fn(*args)`` for every argument tuple; ``map`` yields the results as they finish."""

    name = ""

    def map(self, fn: Callable, jobs: list[tuple]) -> Iterator:
        raise NotImplementedError

    def session(self):
        """A block in which every ``map`` uses the same workers (``hitmem reproduce``: one pool or Ray for all its
        configurations, not one each); without it each ``map`` starts its own and shuts it down."""
        return contextlib.nullcontext(self)

    def describe(self, jobs: int) -> str:
        """What starts for ``jobs`` jobs, for the run's display."""
        return f"{jobs} episode{'s' * (jobs != 1)} in this process"

    def _died(self, exc: BaseException) -> HitmemError:
        first = (str(exc).strip().splitlines() or [""])[0]
        return HitmemError(f"--executor {self.name}: a worker died ({type(exc).__name__}: {first}); the episodes "
                           f"written so far are kept, --resume runs the rest")


class SerialExecutor(Executor):
    """In this process, in order (the runner's per-process environments stay here)."""

    name = "serial"

    def map(self, fn: Callable, jobs: list[tuple]) -> Iterator:
        for args in jobs:
            yield fn(*args)


class PoolExecutor(Executor):
    """A local pool of ``workers`` spawned processes, each keeping its environments between episodes."""

    name = "pool"

    def __init__(self, workers: int):
        self.workers = workers
        self._kept: tuple | None = None  # (pool, phases) while a session is open

    def describe(self, jobs: int) -> str:
        if self._kept is not None:
            return f"{jobs} episodes on the run's {self.workers} worker processes"
        return f"{max(1, min(self.workers, jobs))} worker processes and the text encoder"

    @contextlib.contextmanager
    def session(self, workers: int | None = None):
        """One pool of ``workers`` (default: all) spawned processes and one encoder service for the block."""
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        if self._kept is not None:  # already inside one
            yield self
            return
        # spawn: a forked child would inherit the parent's GL context and MuJoCo state
        ctx = mp.get_context("spawn")
        service, encoder = start_encoder_service(ctx)  # one torch + model for the run, not one per worker
        phases = ctx.Queue()
        pool = ProcessPoolExecutor(max_workers=max(1, workers or self.workers), mp_context=ctx,
                                   initializer=pool_worker_init, initargs=(encoder, phases))
        self._kept = (pool, phases)
        try:
            yield self
        finally:
            self._kept = None
            pool.shutdown(wait=True, cancel_futures=True)
            service.shutdown()
            phases.close()

    def map(self, fn: Callable, jobs: list[tuple]) -> Iterator:
        if self._kept is None:
            with self.session(min(self.workers, len(jobs))):
                yield from self.map(fn, jobs)
            return
        from concurrent.futures import FIRST_COMPLETED, wait

        pool, phases = self._kept
        order = {pool.submit(fn, *args): i for i, args in enumerate(jobs)}
        pending = set(order)
        try:
            while pending:
                finished, _ = wait(pending, timeout=0.25, return_when=FIRST_COMPLETED)
                _drain(phases)
                # a death first (it ends the run), then those finished together in the order they were given
                for fut in sorted(finished, key=lambda f: (not f.exception(), order[f])):
                    pending.discard(fut)
                    if fut.exception() is not None:  # the function catches its own errors: the process died
                        yield from (f.result() for f in pending if f.done() and not f.cancelled()
                                    and not f.exception())
                        raise self._died(fut.exception()) from None
                    yield fut.result()
        finally:
            for fut in pending:  # a map left early (a death, an interrupt): its queued episodes do not run
                fut.cancel()


def _drain(phases) -> None:
    """Hand the workers' queued phases to this process's display (``progress.phase``'s sink)."""
    import queue

    from . import progress

    while True:
        try:
            pid, text = phases.get_nowait()
        except (queue.Empty, OSError, ValueError):
            return
        progress.forward(pid, text)


class RayExecutor(Executor):
    """Ray tasks of one CPU each: on a local Ray started for the run (``workers`` CPUs, shut down after) or on
    the cluster at ``address`` (its CPUs set the parallelism; every node needs this checkout installed, since
    scenes and tasks are read from it). Ray reuses its worker processes, so their environments are kept too."""

    name = "ray"

    def __init__(self, workers: int, address: str | None = None):
        self.workers, self.address = workers, address
        self.ray = _import_ray()

    def describe(self, jobs: int) -> str:
        return f"Ray at {self.address}" if self.address else f"a local Ray of {self.workers} CPUs"

    @contextlib.contextmanager
    def session(self):
        """Ray started (or joined) once for the block; every ``map`` inside reuses it and its worker processes."""
        started = not self.ray.is_initialized()
        if started:
            self._init()
        try:
            yield self
        finally:
            if started:
                self.ray.shutdown()

    def map(self, fn: Callable, jobs: list[tuple]) -> Iterator:
        ray = self.ray
        pending = []
        with self.session():  # Ray started for this map, unless a session (or the caller) started it
            try:
                # no retries: a crash surfaces at once, like the pool's, instead of rerunning an episode that kills
                task = ray.remote(num_cpus=1, max_retries=0, runtime_env={"env_vars": _ray_env()})(fn)
                pending = [task.remote(*args) for args in jobs]
                while pending:
                    (ref,), pending = ray.wait(pending, num_returns=1)
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayError as e:
                        yield from self._finished(pending)
                        raise self._died(e) from None
                    yield result
            finally:
                for ref in pending:
                    ray.cancel(ref, force=True)

    def _init(self) -> None:
        kw = ({"address": self.address} if self.address else
              {"address": "local", "num_cpus": self.workers, "include_dashboard": False,
               "object_store_memory": _RAY_OBJECT_STORE_BYTES})
        try:
            self.ray.init(**kw, log_to_driver=False, ignore_reinit_error=True)
        except (ConnectionError, RuntimeError, ValueError) as e:
            first = (str(e).strip().splitlines() or [""])[0]
            where = f"--address {self.address}" if self.address else "--executor ray"
            raise HitmemError(f"{where}: cannot start Ray: {first}") from None

    def _finished(self, refs: list) -> Iterator:
        """The results among ``refs`` that are already there (the others are cancelled)."""
        ready, _ = self.ray.wait(refs, num_returns=len(refs), timeout=0)
        for ref in ready:
            refs.remove(ref)
            try:
                yield self.ray.get(ref)
            except self.ray.exceptions.RayError:
                continue


def _ray_env() -> dict[str, str]:
    """A Ray task's environment: ``worker_init``'s threads, and this process's ``HITMEM_*`` settings (cache
    folder, LLM endpoint), which a cluster's workers do not inherit."""
    env = {var: os.environ.get(var, value) for var, value in _THREAD_ENV.items()}
    return env | {k: v for k, v in os.environ.items() if k.startswith("HITMEM_")}


def _import_ray():
    try:
        import ray
    except ImportError:
        raise HitmemError("--executor ray: Ray is not installed; pip install 'hitmem_cli[ray]'") from None
    return ray


def make_executor(name: str = "auto", workers: int = 0, address: str | None = None) -> Executor:
    """The executor ``--executor`` names: serial, pool (alias local), ray; ``auto`` is serial for one worker and
    a pool otherwise. ``workers`` 0 means ``default_workers()``; ``address`` (a Ray cluster) only with ray."""
    if workers < 0:
        raise HitmemError(f"--workers: {workers}: must be 0 (the core count) or more")
    workers = workers or default_workers()
    kind = _ALIASES.get(name, name)
    if kind == "auto":
        kind = "serial" if workers <= 1 else "pool"
    if kind not in NAMES:
        raise HitmemError(f"--executor: unknown executor '{name}' ({', '.join(NAMES)})")
    if address and kind != "ray":
        raise HitmemError(f"--address: a Ray cluster address needs --executor ray (this run's executor is {kind})")
    if kind == "ray":
        return RayExecutor(workers, address)
    return PoolExecutor(workers) if kind == "pool" else SerialExecutor()
