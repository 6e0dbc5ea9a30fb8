"""The on-disk exploration cache: a warm folder replays the same episode without exploring, every key ingredient
changes the key, the code version follows the source bytes, damaged entries are re-explored, and the off switch
writes nothing."""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

import numpy as np
import pytest

import hitmem_cli.agent.controller as controller_mod
from hitmem_cli.agent import ExplorationCache
from hitmem_cli.agent.cache import cache_dir, code_version, entries, source_hash
from hitmem_cli.bench.methods import method_episode
from hitmem_cli.bench.spec import Pose, check_against_scene, parse_task
from hitmem_cli.cli import main
from hitmem_cli.errors import HitmemError
from hitmem_cli.perception import NoiseConfig
from hitmem_cli.perception.types import Detection, Percept
from hitmem_cli.sim.env import DynaEnv

TASK = {
    "id": "tiny_apple", "benchmark_version": 1, "scene": "tiny_room", "category": "kitchen",
    "instructions": {"clear": "Pick up the apple and put it on the table.", "medium": "Bring the apple to the table.",
                     "vague": "The apple should be on the table."},
    "subgoals": [["Pick", "Apple"], ["Put", "Apple", "DiningTable"]],
    "targets": {"Apple": "apple_1", "DiningTable": "table_1"},
    "external_agent": [{"trigger": {"before_start": True}, "kind": "other_carrier", "object": "bowl_1",
                        "actions": [["GoToObject", "bowl_1"], ["PickupObject", "bowl_1"], ["GoToObject", "tv_1"],
                                    ["PutObject", "tv_1"]]}],
    "goal": [{"object": "apple_1", "on": "table_1"}],
    "expert": [[["GoToObject", "apple_1"], ["PickupObject", "apple_1"]],
               [["GoToObject", "table_1"], ["PutObject", "table_1"]]],
}
KEY = "ab" * 32
DATA = Path(__file__).parent / "data"


@pytest.fixture()
def folder(tmp_path, monkeypatch):
    """This test's own cache folder (the entries live in its explore/ subfolder)."""
    monkeypatch.setenv("HITMEM_CACHE_DIR", str(tmp_path))
    return tmp_path / "explore"


@pytest.fixture(scope="module")
def task(tiny_scene):
    t = parse_task(TASK)
    check_against_scene(t, tiny_scene)
    return t


def _comparable(row: dict) -> dict:
    return {k: v for k, v in row.items() if k not in ("wall_s", "timing")}


def _run(env, task, cache) -> dict:
    return method_episode("hitmem")(env, task, seed=0, level="clear", planner="rule", cache=cache).to_json()


def test_warm_disk_cache_gives_the_same_row_without_exploring(tiny_env, task, folder, monkeypatch):
    cold = ExplorationCache()
    first = _run(tiny_env, task, cold)
    assert not first["error"] and first["exploration_steps"] > 0
    assert (cold.misses, cold.disk_misses, cold.disk_hits) == (1, 1, 0)
    assert len(entries(folder)) == 1 and not list(folder.glob("*.tmp"))

    def no_exploring(*args, **kwargs):
        raise AssertionError("the warm run explored")

    monkeypatch.setattr(controller_mod.FrontierExplorer, "run", no_exploring)
    warm = ExplorationCache()  # a new process's empty LRU: only the disk can hit
    again = _run(tiny_env, task, warm)
    assert (warm.misses, warm.disk_hits, warm.disk_misses) == (1, 1, 0)
    assert _comparable(again) == _comparable(first)
    third = _run(tiny_env, task, warm)  # the disk hit went into the LRU
    assert (warm.hits, warm.disk_hits) == (1, 1)
    assert _comparable(third) == _comparable(first)


def _key(env, task, seed=0, noise=NoiseConfig.default(), steps=200):  # noqa: B008
    return ExplorationCache.key(env, task, seed, noise, steps)


def _scene_env_key(path, task):
    with DynaEnv(str(path), render_rgb=False) as env:
        env.reset()
        return _key(env, task)


def test_every_ingredient_changes_the_key(tiny_env, tiny_scene, task, tmp_path):
    base = _key(tiny_env, task)
    assert _key(tiny_env, task) == base and len(base) == 64
    variants = {
        "seed": _key(tiny_env, task, seed=1),
        "noise none": _key(tiny_env, task, noise=NoiseConfig.none()),
        "one noise knob": _key(tiny_env, task, noise=dataclasses.replace(NoiseConfig.default(), confusion_p=0.2)),
        "explorer budget": _key(tiny_env, task, steps=100),
        "ego pose": _key(tiny_env, task.model_copy(update={"ego": Pose(position=(1.0, 0.5), heading_deg=90)})),
    }
    with DynaEnv(tiny_scene, width=200, height=200, render_rgb=False) as small:
        small.reset()
        variants["image size"] = _key(small, task)
    text = (DATA / "tiny_room.yaml").read_text()
    moved = text.replace("{id: bowl_1, category: Bowl, on: table_1}", "{id: bowl_1, category: Bowl, on: table_1, "
                                                                       "at: [0.2, 0.1]}")
    assert moved != text
    for name, body in (("same", text), ("moved", moved)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "tiny_room.yaml").write_text(body)
    variants["bowl moved"] = _scene_env_key(tmp_path / "moved" / "tiny_room.yaml", task)
    assert all(k != base for k in variants.values()), [n for n, k in variants.items() if k == base]
    assert len(set(variants.values())) == len(variants)
    assert _scene_env_key(tmp_path / "same" / "tiny_room.yaml", task) == base  # the path is not the scene


def test_the_key_names_the_encoders_model_not_its_class(tiny_env, task, monkeypatch):
    # a pool worker's RemoteEncoder and a serial or Ray worker's MiniLMEncoder give the same vectors: one entry
    import hitmem_cli.agent.cache as cache_mod
    from hitmem_cli.perception.embeddings import MiniLMEncoder, RemoteEncoder, TextEncoder

    keys = {}
    for name, enc in (("local", MiniLMEncoder()), ("remote", RemoteEncoder(remote=None)), ("other", TextEncoder())):
        monkeypatch.setattr(cache_mod, "get_encoder", lambda enc=enc: enc)
        keys[name] = _key(tiny_env, task)
    assert keys["local"] == keys["remote"] != keys["other"]


def test_code_version_follows_the_source_bytes(tmp_path):
    import mujoco

    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "sub" / "b.py").write_text("y = 2\n")
    h = source_hash([pkg])
    assert source_hash([pkg]) == h
    (pkg / "a.py").write_text("x = 2\n")
    assert source_hash([pkg]) != h
    (pkg / "a.py").write_text("x = 1\n")
    assert source_hash([pkg]) == h
    (pkg / "notes.txt").write_text("not code")
    assert source_hash([pkg]) == h
    (pkg / "sub" / "b.py").rename(pkg / "sub" / "c.py")  # same bytes, another module
    assert source_hash([pkg]) != h
    assert source_hash([pkg / "a.py"]) != source_hash([pkg])
    assert f"mujoco={mujoco.__version__}" in code_version()


def _percept() -> Percept:
    det = Detection("Apple", 0.9, np.ones((4, 4), bool), (0, 0, 4, 4), np.zeros((3, 3)), np.zeros(3),
                    np.ones(4, np.float32) / 2, 16, 1.0, 0)
    return Percept(0, np.zeros(3), np.eye(3), (det,), (), np.ones((4, 4), np.float32), np.eye(3))


def test_entries_are_one_zlib_stream_of_a_pickle_read_and_written_piecewise(tmp_path):
    import pickle
    import zlib

    from hitmem_cli.agent.cache import _CHUNK, _read, _write

    depth = np.arange(3 * _CHUNK, dtype=np.float32).reshape(-1, 64)  # 12 MB: many chunks each way
    entry = (5, [dataclasses.replace(_percept(), depth=depth)], np.arange(3.0))
    _write(tmp_path / "new.pkl", entry)
    steps, percepts, ego_map = pickle.loads(zlib.decompress((tmp_path / "new.pkl").read_bytes()))  # one stream
    assert steps == 5 and np.array_equal(percepts[0].depth, depth) and np.array_equal(ego_map, entry[2])
    (tmp_path / "old.pkl").write_bytes(zlib.compress(pickle.dumps(entry, protocol=pickle.HIGHEST_PROTOCOL), 1))
    for name in ("new.pkl", "old.pkl"):  # and what the one-shot writer of before wrote reads the same
        steps, percepts, ego_map = _read(tmp_path / name)
        assert steps == 5 and np.array_equal(percepts[0].depth, depth) and np.array_equal(ego_map, entry[2])


def test_damaged_entry_is_a_miss_with_a_warning_and_is_rewritten(folder, capsys):
    ExplorationCache().put(KEY, 7, [_percept()], np.zeros(3))
    path = folder / f"{KEY}.pkl"
    good = path.read_bytes()
    for damage in (good[: len(good) // 2], b"not a cache entry", b""):
        path.write_bytes(damage)
        cache = ExplorationCache()
        assert cache.get(KEY) is None and cache.disk_misses == 1
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith(f"warning: {path}: unreadable")
        cache.put(KEY, 7, [_percept()], np.zeros(3))  # what the controller does after exploring again
        steps, percepts, ego_map = ExplorationCache().get(KEY)
        assert steps == 7 and percepts[0].detections[0].mask is None  # masks stay out of the cache
        np.testing.assert_array_equal(percepts[0].depth, np.ones((4, 4)))
    assert not list(folder.glob("*.tmp"))


def test_the_folder_keeps_under_its_cap_dropping_the_least_recently_used(folder, monkeypatch):
    keys = [f"{k:02d}" * 32 for k in range(3)]
    for k in keys:
        ExplorationCache().put(k, 1, [_percept()], np.zeros(3))
    size = (folder / f"{keys[0]}.pkl").stat().st_size
    for age, k in enumerate(keys):  # written oldest first; then keys[0] is read, so keys[1] is the oldest
        os.utime(folder / f"{k}.pkl", (1000 + age, 1000 + age))
    assert ExplorationCache().get(keys[0]) is not None
    monkeypatch.setenv("HITMEM_CACHE_MAX_GB", str(2.5 * size / 2**30))
    ExplorationCache().put("ff" * 32, 1, [_percept()], np.zeros(3))
    assert sorted(p.stem for p in folder.glob("*.pkl")) == sorted([keys[0], "ff" * 32])
    monkeypatch.setenv("HITMEM_CACHE_MAX_GB", "lots")
    with pytest.raises(HitmemError, match="^HITMEM_CACHE_MAX_GB: 'lots' is not a number"):
        ExplorationCache().put(KEY, 1, [_percept()], np.zeros(3))


def test_commands_that_replay_their_pre_explorations_make_room_for_them(folder, monkeypatch):
    from hitmem_cli.agent.cache import ENTRY_MB, make_room

    monkeypatch.delenv("HITMEM_CACHE_MAX_GB", raising=False)
    said = []
    rooms = [f"room_{k}" for k in range(100)]
    # 3 configurations share the default noise over 100 tasks; 2 others have a noise of their own over 40 each
    uses = [("default", c, rooms) for c in "abc"] + [("dropout", "d", rooms[:40]), ("sigma", "e", rooms[40:80])]
    need = 3 * (100 + 40) * ENTRY_MB / 1024  # 3 seeds x (the shared entries + the largest run's own)
    assert need > 4
    assert make_room(uses, 3, said.append) == 13.2 and need == 13.125  # to the next tenth of a GB
    assert os.environ["HITMEM_CACHE_MAX_GB"] == "13.2" and "for 420 pre-explorations at a time" in said[0]
    said.clear()
    assert make_room(uses, 3, said.append) is None and not said  # set now: it holds them
    monkeypatch.setenv("HITMEM_CACHE_MAX_GB", "2")  # the user's own cap: kept, with a warning
    assert make_room(uses, 3, said.append) is None and os.environ["HITMEM_CACHE_MAX_GB"] == "2"
    assert said == [f"warning: HITMEM_CACHE_MAX_GB=2 holds fewer than the 420 pre-explorations this command "
                    f"replays (about {need:.0f} GB): each run will explore its tasks again"]
    monkeypatch.delenv("HITMEM_CACHE_MAX_GB")
    assert make_room([("default", "a", rooms), ("none", "b", rooms)], 3, said.append) is None  # nothing replayed
    assert make_room(uses[:3], 1, said.append) is None  # 100 entries fit the default 4 GB
    monkeypatch.setenv("HITMEM_CACHE_DIR", "off")
    assert make_room(uses, 3, said.append) is None and "HITMEM_CACHE_MAX_GB" not in os.environ


def test_every_hit_is_a_private_ego_map(folder):
    ExplorationCache().put(KEY, 3, [_percept()], np.zeros(3))
    cache = ExplorationCache()
    first = cache.get(KEY)[2]  # from disk
    first[0] = 5.0
    assert cache.disk_hits == 1 and cache.get(KEY)[2][0] == 0.0  # from the LRU, not the mutated copy
    assert ExplorationCache().get(KEY)[2][0] == 0.0


def test_off_writes_nothing_and_the_default_folders(tmp_path, monkeypatch):
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    for value in ("off", "None"):
        monkeypatch.setenv("HITMEM_CACHE_DIR", value)
        assert cache_dir() is None
        cache = ExplorationCache()
        cache.put(KEY, 3, [_percept()], np.zeros(3))
        assert cache.get(KEY) is not None  # the in-process level still works
        assert ExplorationCache().get(KEY) is None
    assert not any(tmp_path.iterdir())
    monkeypatch.delenv("HITMEM_CACHE_DIR")
    assert cache_dir() == tmp_path / "xdg" / "hitmem" / "explore"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert cache_dir() == tmp_path / "home" / ".cache" / "hitmem" / "explore"


def test_cli_cache_options_and_commands(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("HITMEM_CACHE_DIR", str(tmp_path / "before"))  # restored after the test
    for argv in (["run", "--no-cache", "--method", "nosuch"], ["ablate", "nosuch", "--no-cache"]):
        with pytest.raises(SystemExit) as e:  # the bad method / suite fails after the option took effect
            main(argv)
        assert e.value.code == 2 and os.environ["HITMEM_CACHE_DIR"] == "off"
    with pytest.raises(SystemExit) as e:
        main(["run", "--no-cache", "--cache-dir", str(tmp_path), "--method", "hitmem"])
    assert e.value.code == 2 and "not both" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["run", "--cache-dir", str(tmp_path / "mine"), "--method", "nosuch"])
    assert cache_dir() == tmp_path / "mine" / "explore"
    ExplorationCache().put(KEY, 3, [_percept()], np.zeros(3))
    capsys.readouterr()
    for argv, said in ((["cache", "info"], "1 entries"), (["cache", "clear"], "removed 1 entries"),
                       (["cache", "info"], "0 entries")):
        with pytest.raises(SystemExit) as e:
            main([*argv, "--cache-dir", str(tmp_path / "mine")])
        assert e.value.code == 0 and said in capsys.readouterr().out
    monkeypatch.setenv("HITMEM_CACHE_DIR", "off")
    with pytest.raises(SystemExit):
        main(["cache", "info"])
    assert "off" in capsys.readouterr().out
