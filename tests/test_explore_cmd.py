"""`hitmem explore`: pre-exploration plus memory building, judged against ground truth, on the tiny room."""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from hitmem_cli.cli import main


def test_explore_reports_memory_quality_and_writes_a_map(capsys, tmp_path):
    with pytest.raises(SystemExit) as e:
        main(["explore", "tests/data/tiny_room.yaml", "--noise", "none", "--json", "--out", str(tmp_path)])
    assert e.value.code == 0
    report = json.loads(capsys.readouterr().out)
    assert report["returned"] and report["coverage"] > 0.8 and report["exploration_steps"] > 4
    assert report["floor_m2"] > 0 and report["budget"] == 200  # a room: the budget does not scale
    assert report["steps_per_m2"] == pytest.approx(report["exploration_steps"] / report["floor_m2"], abs=0.01)
    assert report["objects_seen"] >= 2 and report["recall"] >= 0.5 and report["precision"] >= 0.5
    assert report["position_error_m"] < 0.1 and report["carriers"] >= 2
    pic = np.asarray(Image.open(tmp_path / "map.png"))
    assert pic.ndim == 3 and pic.shape[0] > 50 and len(np.unique(pic.reshape(-1, 3), axis=0)) >= 4


def test_explore_rejects_an_unknown_noise_setting(capsys):
    with pytest.raises(SystemExit) as e:
        main(["explore", "tests/data/tiny_room.yaml", "--noise", "loud"])
    assert e.value.code == 2 and "--noise" in capsys.readouterr().err


def test_explore_budget_caps_the_exploration_and_a_bad_one_is_refused(capsys):
    with pytest.raises(SystemExit) as e:
        main(["explore", "tests/data/tiny_room.yaml", "--noise", "none", "--json", "--budget", "3"])
    assert e.value.code == 0
    report = json.loads(capsys.readouterr().out)
    assert report["budget"] == 3 and report["stop"] == "budget" and report["returned"]
    with pytest.raises(SystemExit) as e:
        main(["explore", "tests/data/tiny_room.yaml", "--budget", "0"])
    err = capsys.readouterr().err
    assert e.value.code == 2 and "--budget" in err and len(err.strip().splitlines()) == 1
