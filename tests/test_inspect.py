"""Episode inspection: a recorded smoke episode (video, trace) against its unrecorded row, `hitmem replay`,
`--record` as an episode option outside the run's config, and the drawing and sector on hand-built inputs."""

from __future__ import annotations

import contextlib
import io
import json
import sys
import types
from types import SimpleNamespace

import numpy as np
import pytest
from PIL import Image
from test_baselines_static import cup, table
from test_baselines_static import see as cg_see
from test_retrieval import by_label, living_room

from hitmem_cli.bench import runner
from hitmem_cli.bench.episode import EpisodeResult
from hitmem_cli.cli import main
from hitmem_cli.errors import HitmemError
from hitmem_cli.explore import FREE
from hitmem_cli.images import turbo
from hitmem_cli.inspect import record_paths, relocation_sector
from hitmem_cli.inspect.replay import ReplayReport
from hitmem_cli.inspect.video import SECTOR_RGBA, EpisodeVideo, VideoWriter
from hitmem_cli.methods.conceptgraphs import ConceptGraphs
from hitmem_cli.methods.dynamem import DynaMem
from hitmem_cli.methods.hitmem import memory_snapshot
from hitmem_cli.methods.retrieval import HitMemSearch, relocation_candidates
from hitmem_cli.perception import get_encoder
from hitmem_cli.perception.types import AgentSighting

TASK = "smoke_bathroom"


@pytest.fixture(scope="module")
def enc():
    return get_encoder()


@pytest.fixture(scope="module")
def smoke():
    return runner.load_tasks(TASK)


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, smoke):
    """A one-episode HitMem run (not recorded), then `hitmem replay` of it (recorded into the run folder)."""
    run_dir = tmp_path_factory.mktemp("run")
    (row,), _ = runner.run("hitmem", smoke, run_dir, workers=1, progress=lambda _: None)
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as e:
        main(["replay", str(run_dir), TASK])
    video, trace = record_paths(run_dir, TASK, 0, "clear")
    return SimpleNamespace(row=row, code=e.value.code, out=out.getvalue(), video=video,
                           trace=json.loads(trace.read_text()))


def test_replay_reproduces_the_stored_row_and_says_so(recorded):
    assert recorded.code == 0, recorded.out
    assert "matches the stored row" in recorded.out
    assert "so does every other field but wall times" in recorded.out  # recording changed nothing in the row
    assert f"wrote {recorded.video}" in recorded.out


def test_recorded_gif_has_a_frame_per_execution_step(recorded):
    gif = Image.open(recorded.video)
    assert gif.size == (800, 400) and gif.n_frames > 1  # RGB view 400 x 400 beside a 400 x 400 map
    assert recorded.video.stat().st_size < 10 * 2**20
    ticks = recorded.trace["video"]["frame_ticks"]
    assert gif.n_frames == len(ticks) and ticks == sorted(ticks)
    execution = {s["tick"] for s in recorded.trace["steps"] if s["phase"] != "exploration"}
    assert execution <= set(ticks)  # every ego step of the execution is shown; no pre-exploration frame
    assert min(ticks) >= recorded.row["exploration_steps"]


def test_trace_steps_and_searches_are_the_rows(recorded):
    t, row = recorded.trace, recorded.row
    assert (t["task"], t["seed"], t["level"], t["method"]) == (TASK, 0, "clear", "hitmem")
    assert len(t["steps"]) == row["steps"]
    assert sum(s["phase"] == "exploration" for s in t["steps"]) == row["exploration_steps"]
    assert [s["tick"] for s in t["steps"]] == sorted({s["tick"] for s in t["steps"]})  # one per tick, in order
    assert t["steps"][-1]["action"] == "Done" and t["steps"][-1]["command"] == "Done"
    assert len(t["agent_sightings"]) == row["method_info"]["trajectory_len"]  # every perceived frame was traced
    assert t["plan"] == row["method_info"]["plan"] and [g["subgoal"] for g in t["subgoals"]] == t["plan"]
    assert {k: t["result"][k] for k in ("success", "steps", "goal_met")} == {k: row[k] for k in (
        "success", "steps", "goal_met")}
    searches = [s for g in t["subgoals"] for s in g["searches"]]
    assert [s["entry"] for s in searches] == row["method_info"]["searches"]
    for s in searches:  # one candidate per attempt, with its verdict and its boxes
        assert [(c["node_id"], c["found"]) for c in s["candidates"]] == [(a["node_id"], a["found"])
                                                                       for a in s["entry"]["attempts"]]
        for c in s["candidates"]:
            assert len(c["bbox_min"]) == 3 and c["visited"] == (c["reach_m"] <= 1.5)


def test_replay_reports_a_difference(recorded):
    stored = {**recorded.row, "steps": recorded.row["steps"] + 2}
    report = ReplayReport(TASK, 0, "clear", "hitmem", recorded.row, stored)
    assert not report.matches and f"steps {recorded.row['steps']} (stored {stored['steps']})" in report.lines()[1]
    other = ReplayReport(TASK, 0, "clear", "hitmem", recorded.row, {**recorded.row, "failure": "x", "wall_s": 9})
    assert other.matches and "other fields differ: failure" in other.lines()[1]


def _config(**over) -> dict:
    return {"method": "hitmem", "tasks": [TASK], "seeds": 1, "levels": ["clear"],
            "options": {"planner": "rule", "noise": "default", "params": {}}, **over}


@pytest.mark.parametrize("args, config, expected", [
    ([TASK], None, "config.json: not found"),
    (["smoke_bathrom"], _config(), "config.json: tasks: the run has no task 'smoke_bathrom'. Did you mean: smoke_"),
    ([TASK, "--seed", "2"], _config(), "config.json: seeds: the run has seeds 0..0, not 2"),
    ([TASK, "--level", "vague"], _config(), "config.json: levels:"),
    ([TASK], {k: v for k, v in _config().items() if k != "options"}, "config.json: options: missing"),
    ([TASK], _config(method="expert"), "config.json: method: the expert method is not recorded"),
])
def test_replay_bad_input_is_one_line(tmp_path, capsys, args, config, expected):
    if config is not None:
        (tmp_path / "config.json").write_text(json.dumps(config))
    with pytest.raises(SystemExit) as e:
        main(["replay", str(tmp_path), *args])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and expected in err and str(tmp_path) in err


def test_record_reaches_the_episode_but_not_the_config(tmp_path, smoke, monkeypatch):
    seen = []

    def fake_episode(method, task, seed, level, options):
        seen.append(options)
        return EpisodeResult(task.id, task.scene, task.category, method, seed, level, goal_total=1).to_json()

    monkeypatch.setattr(runner, "_episode", fake_episode)
    runner.run("hitmem", smoke, tmp_path, workers=1, progress=lambda _: None, record=tmp_path / "rec")
    assert seen[0]["record"] == (tmp_path / "rec").absolute()
    config = json.loads((tmp_path / "config.json").read_text())
    assert "record" not in json.dumps(config["options"])
    # the same run resumes without --record (and would with it): the config is the same
    rows, _ = runner.run("hitmem", smoke, tmp_path, workers=1, resume=True, progress=lambda _: None)
    assert len(rows) == 1 and len(seen) == 1
    with pytest.raises(HitmemError, match="--record: the expert method is not recorded"):
        runner.run("expert", smoke, tmp_path / "x", workers=1, record=tmp_path / "rec")


def test_run_record_flag_refuses_the_expert(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        main(["run", "--method", "expert", "--tasks", TASK, "--out", str(tmp_path), "--record"])
    err = capsys.readouterr().err
    assert e.value.code == 2 and "--record: the expert method is not recorded" in err
    assert not (tmp_path / "episodes.jsonl").exists()


# ---------------------------------------------------------------- the sector, the snapshot, the drawing


def test_relocation_sector_is_the_one_relocation_uses(enc):
    mem = living_room(enc)  # the human walked east past the book
    book = by_label(mem, "Book")[0]
    s = HitMemSearch(mem, "Book", encoder=enc)
    first = s.next()
    assert relocation_sector(s) is None  # no conflict yet
    s.report(first, found=False)
    sector = relocation_sector(s)
    assert sector["apex"] == pytest.approx(book.position[:2], abs=1e-3)
    assert abs(sector["direction_deg"]) < 15 and sector["half_angle_deg"] == pytest.approx(90.0)
    ranked = relocation_candidates(mem, "Book", pos_last=s.pos_last, encoder=enc)
    assert set(sector["inside"]) == {c.node_id for c in ranked if c.stage == "trajectory"} != set()
    assert relocation_sector(SimpleNamespace(relocation_started=True)) is None  # not a HitMem search


def test_snapshots_read_the_memory_without_changing_it(enc):
    mem = living_room(enc)
    version = mem.to_dict()
    nodes = memory_snapshot(mem)
    assert mem.to_dict() == version and len(nodes) == len(mem)
    by_cat = {n["category"]: n for n in nodes}
    assert by_cat["DiningTable"]["role"] == "carrier" and by_cat["DiningTable"]["activeness"] == 1.0  # no decay
    assert by_cat["Apple"]["parent"] == by_cat["DiningTable"]["id"] and 0 < by_cat["Apple"]["activeness"] < 1
    cg = ConceptGraphs(enc)
    cg_see(cg, enc, 1, [("DiningTable", table()), ("Cup", cup(0, 0))])
    assert sorted((n["category"], n["role"], n["activeness"]) for n in cg.snapshot()) == [
        ("Cup", None, None), ("DiningTable", None, None)]
    assert DynaMem(enc).snapshot() == []  # the default: voxels, nothing to draw


class _Frames:
    """A VideoWriter stand-in that keeps the frames."""

    def __init__(self):
        self.frames = []

    def add(self, frame):
        self.frames.append(frame)

    def close(self):
        return []


def _obs(tick, pose=(0.0, -1.5, 90, 0.0)):
    return SimpleNamespace(tick=tick, rgb=np.zeros((400, 400, 3), np.uint8), ego_pose=pose)


def test_video_draws_memory_sector_sightings_and_keeps_every_fourth_human_tick(enc):
    mem = living_room(enc)
    s = HitMemSearch(mem, "Book", encoder=enc)
    s.report(s.next(), found=False)
    shelf = s.next()
    nodes = [{"id": 1, "category": "Apple", "role": "carried", "position": [-2.0, 1.5, 0.5], "activeness": 1.0,
              "parent": None}, {"id": 2, "category": "Cup", "role": None, "position": [-2.0, -1.5, 0.5],
                                "activeness": None, "parent": None}]
    frames = _Frames()
    video = EpisodeVideo(SimpleNamespace(snapshot=lambda: nodes), frames)
    ego_map = SimpleNamespace(state=np.full((121, 81), FREE, np.uint8), x0=-3.0, y0=-2.0, cell_m=0.05)  # 6 x 4 m
    video.on_candidate("Book", shelf, s)
    sighting = SimpleNamespace(agents=(AgentSighting(np.array([-2.0, 0.0, 0.0]), 1),))
    for tick in range(2, 10):  # the human's burst: 8 ticks before the ego's next action
        video.on_frame(_obs(tick), sighting, "navigation", ego_map)
    video.on_frame(_obs(10), SimpleNamespace(agents=()), "search", ego_map)
    video.on_step(SimpleNamespace(name="GoToPosition"), {"frames": [_obs(10)]}, "search")
    assert video.ticks == [2, 6, 10]
    frame = frames.frames[-1]
    assert frame.shape == (400, 800, 3) and not frame[:, :400].any()  # the camera's (black) view on the left
    view = video._view

    def px(x, y):
        u, v = view.px(x, y)
        return frame[int(v), 400 + int(u)].astype(int)

    free = np.array([250, 250, 250])
    blend = (free * (255 - SECTOR_RGBA[3]) + np.array(SECTOR_RGBA[:3]) * SECTOR_RGBA[3]) / 255
    assert np.abs(px(2.5, -1.5) - blend).max() <= 2  # east of the book: inside the half-plane sector
    assert (px(-2.5, -0.5) == free).all()  # west: outside
    assert (px(-2.0, 1.5) == turbo(1.0)).all() and (px(-2.0, -1.5) == [150, 150, 150]).all()  # A 1; no decay
    assert (px(-2.0, 0.0) == [200, 0, 200]).all()  # the human where perception saw it
    box = shelf.bbox_min[:2]
    assert (px(box[0] + 0.01, box[1] + 0.01) == [250, 200, 0]).all()  # the candidate's box, yellow


def test_mp4_beside_the_gif_only_when_imageio_is_there(tmp_path, monkeypatch):
    frame = np.zeros((16, 32, 3), np.uint8)
    monkeypatch.setitem(sys.modules, "imageio", None)  # not installed
    plain = VideoWriter(tmp_path / "a.gif", scale=0.5)
    plain.add(frame)
    plain.add(frame + 80)
    assert plain.close() == [tmp_path / "a.gif"] and Image.open(tmp_path / "a.gif").size == (16, 8)
    got = []
    writer = SimpleNamespace(append_data=got.append, close=lambda: got.append("closed"))
    v2 = types.ModuleType("imageio.v2")
    v2.get_writer = lambda path, fps, macro_block_size: got.append((path, fps)) or writer
    monkeypatch.setitem(sys.modules, "imageio", types.ModuleType("imageio"))
    monkeypatch.setitem(sys.modules, "imageio.v2", v2)
    monkeypatch.setattr(sys.modules["imageio"], "v2", v2, raising=False)
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", types.ModuleType("imageio_ffmpeg"))
    both = VideoWriter(tmp_path / "b.gif")
    both.add(frame)
    both.add(frame + 80)  # Pillow merges equal frames into one longer one
    assert both.close() == [tmp_path / "b.gif", tmp_path / "b.mp4"]
    assert got[0] == (str(tmp_path / "b.mp4"), 8.0) and len(got) == 4 and got[-1] == "closed"
    assert Image.open(tmp_path / "b.gif").info["duration"] == 120  # 8 fps: 125 ms, GIF delays are in 1/100 s
