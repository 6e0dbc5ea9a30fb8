"""Executors: serial, a process pool and Ray write the same episodes.jsonl; bad names, a stray --address, a missing
Ray and a dying worker are one-line errors; a run resumes under another executor."""

from __future__ import annotations

import importlib.util
import json
import os
import sys

import pytest

from hitmem_cli.bench.executors import PoolExecutor, RayExecutor, SerialExecutor, default_workers, make_executor
from hitmem_cli.bench.runner import load_tasks
from hitmem_cli.bench.runner import run as run_all
from hitmem_cli.cli import main
from hitmem_cli.errors import HitmemError

TASKS = ("smoke_bathroom", "smoke_living_room")  # the two quickest smoke tasks for HitMem
WALL_TIMES = ("wall_s", "timing")
DIE = "__import__('os')._exit(3)"  # a job that kills its worker process (``eval`` is picklable everywhere)
NO_RAY = importlib.util.find_spec("ray") is None


def _quiet(_):
    pass


def _strip(row: dict) -> dict:
    return {k: v for k, v in row.items() if k not in WALL_TIMES}


def _comparable(path) -> list[str]:
    """episodes.jsonl's lines with the wall times removed, re-serialized as the runner writes them."""
    return [json.dumps(_strip(json.loads(line)), sort_keys=True) for line in path.read_text().splitlines()]


@pytest.fixture(scope="module")
def tasks():
    by_id = {t.id: t for t in load_tasks("smoke")}
    return [by_id[i] for i in TASKS]


@pytest.fixture(scope="module")
def serial_run(tasks, tmp_path_factory):
    """HitMem on the two tasks in this process; it fills the session's exploration cache, which the other
    executors' workers then read (the cache's own tests check that a replay gives the same episode)."""
    out = tmp_path_factory.mktemp("serial")
    run_all("hitmem", tasks, out, executor="serial", progress=_quiet)
    return out


def _same_as_serial(serial_run, tasks, out, **kw):
    rows, _ = run_all("hitmem", tasks, out, progress=_quiet, **kw)
    assert [r["task"] for r in rows] == list(TASKS) and not any(r["error"] for r in rows)
    assert _comparable(out / "episodes.jsonl") == _comparable(serial_run / "episodes.jsonl")
    assert (out / "table.md").read_text() == (serial_run / "table.md").read_text()
    config = json.loads((out / "config.json").read_text())
    assert not {"executor", "workers", "address"} & set(config)


def test_a_pool_of_two_writes_what_serial_writes(serial_run, tasks, tmp_path):
    _same_as_serial(serial_run, tasks, tmp_path / "pool", executor="pool", workers=2)


@pytest.mark.skipif(NO_RAY, reason="Ray is not installed (pip install 'hitmem_cli[ray]')")
def test_ray_with_two_workers_writes_what_serial_writes(serial_run, tasks, tmp_path):
    import ray

    _same_as_serial(serial_run, tasks, tmp_path / "ray", executor="ray", workers=2)
    assert not ray.is_initialized()  # the local Ray it started is shut down


def test_a_pool_run_resumes_under_the_serial_executor(tasks, tmp_path):
    out = tmp_path / "expert"
    rows, _ = run_all("expert", tasks, out, executor="pool", workers=2, progress=_quiet)
    config = json.loads((out / "config.json").read_text())
    (out / "episodes.jsonl").write_text(json.dumps(rows[0], sort_keys=True) + "\n")  # as if killed after one
    said = []
    again, _ = run_all("expert", tasks, out, executor="serial", resume=True, progress=said.append)
    assert "resuming: 1 of 2 episodes already done" in said
    assert [_strip(r) for r in again] == [_strip(r) for r in rows]
    assert json.loads((out / "config.json").read_text()) == config


def _encode_in_worker(texts):
    from hitmem_cli.perception import get_encoder

    enc = get_encoder()
    return type(enc).__name__, enc.encode(texts), "torch" in sys.modules


def test_pool_workers_share_one_encoder_process_and_get_its_exact_vectors():
    import numpy as np
    import torch

    from hitmem_cli.perception.embeddings import MiniLMEncoder

    texts = ["a photo of a cup", "a photo of a mug", "the thing I wear on my wrist"]
    ((name, vecs, torch_in_worker),) = list(PoolExecutor(1).map(_encode_in_worker, [(texts,)]))
    assert name == "RemoteEncoder" and not torch_in_worker  # the worker never loaded the model
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # the service runs one thread, as workers and the CLI do (worker_init)
    try:
        local = MiniLMEncoder().encode(texts)
    finally:
        torch.set_num_threads(threads)
    assert vecs.dtype == np.float32 and np.array_equal(vecs, local)


def _pid(_):
    return os.getpid()


def test_a_session_keeps_one_pool_for_every_map_inside_it():
    """hitmem reproduce runs every configuration in one executor session: the same worker processes (with their
    scenes and the encoder service) serve every map; outside a session each map starts and stops its own."""
    ex = PoolExecutor(1)
    with ex.session():
        first, again = set(ex.map(_pid, [(0,), (1,)])), set(ex.map(_pid, [(2,)]))
    assert first == again and len(first) == 1 and os.getpid() not in first
    assert set(ex.map(_pid, [(3,)])) != first  # a new pool: the session's was shut down


def test_the_encoder_service_loads_its_model_before_the_first_request(monkeypatch):
    # the workers' imports and the model's load overlap; the load runs on its own thread of the service
    import threading

    from hitmem_cli.bench import executors
    from hitmem_cli.perception.embeddings import MiniLMEncoder

    loads = []
    monkeypatch.setattr(MiniLMEncoder, "load", lambda self: loads.append(threading.current_thread().name))
    executors._service_encoder()
    for t in threading.enumerate():
        if t.name == "encoder-load":
            t.join(timeout=10)
    assert loads == ["encoder-load"]


def test_make_executor_names_aliases_and_worker_counts(monkeypatch):
    assert isinstance(make_executor("auto", 1), SerialExecutor)
    assert isinstance(make_executor("auto", 3), PoolExecutor) and make_executor("auto", 3).workers == 3
    assert make_executor("local", 2).name == "pool"
    monkeypatch.setattr("os.cpu_count", lambda: 64)
    assert default_workers() == 8 and make_executor("pool", 0).workers == 8
    with pytest.raises(HitmemError, match=r"^--executor: unknown executor 'rayy' \(serial, pool, ray\)$"):
        make_executor("rayy", 2)
    with pytest.raises(HitmemError, match="^--address: .*--executor ray"):
        make_executor("pool", 2, "10.0.0.1:6379")
    with pytest.raises(HitmemError, match="^--workers: -1"):
        make_executor("serial", -1)


def test_a_bad_executor_fails_before_the_run_writes_anything(tasks, tmp_path):
    with pytest.raises(HitmemError, match="--executor: unknown executor 'threads'"):
        run_all("expert", tasks, tmp_path / "never", executor="threads", progress=_quiet)
    assert not (tmp_path / "never").exists()


def test_missing_ray_says_how_to_install_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    with pytest.raises(HitmemError, match=r"^--executor ray: Ray is not installed; pip install 'hitmem_cli\[ray\]'$"):
        make_executor("ray", 2)


def test_a_dying_pool_worker_keeps_what_finished_and_names_the_executor():
    got = []
    with pytest.raises(HitmemError, match="^--executor pool: a worker died .*--resume runs the rest$"):
        for result in PoolExecutor(1).map(eval, [("1 + 1",), ("2 * 3",), (DIE,), ("4",)]):
            got.append(result)
    assert sorted(got) == [2, 6]  # the executor yields in finishing order; two may finish in one wait


@pytest.mark.skipif(NO_RAY, reason="Ray is not installed (pip install 'hitmem_cli[ray]')")
def test_a_dying_ray_worker_keeps_what_finished_and_names_the_executor():
    def evaluate(expr):  # a local function: Ray pickles it by value (and refuses builtins like eval)
        return eval(expr)

    got = []
    with pytest.raises(HitmemError, match="^--executor ray: a worker died \\(WorkerCrashedError"):
        for result in RayExecutor(1).map(evaluate, [("1 + 1",), ("2 * 3",), (DIE,)]):
            got.append(result)
    assert sorted(got) == [2, 6]  # the executor yields in finishing order; two may finish in one wait


@pytest.mark.parametrize("argv, needle", [
    (["--executor", "bogus"], "--executor: unknown executor 'bogus' (serial, pool, ray)"),
    (["--executor", "serial", "--address", "10.0.0.1:6379"], "--address: "),
])
@pytest.mark.parametrize("command", [["run", "--out", "OUT"], ["ablate", "components", "--out", "OUT"]])
def test_the_cli_rejects_a_bad_executor_in_one_line(command, argv, needle, tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        main([c.replace("OUT", str(tmp_path / "out")) for c in command] + argv)
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and needle in err, err
    assert not (tmp_path / "out").exists()
