"""The commands a new user runs: list, render, export, demo."""

from __future__ import annotations

import json

import mujoco
import numpy as np
import pytest
from PIL import Image

from hitmem_cli.cli import main


def _ok(capsys, *argv):
    with pytest.raises(SystemExit) as e:
        main(list(argv))
    out = capsys.readouterr()
    assert e.value.code == 0, out.err
    return out.out


def test_scenes_list_json_has_every_scene(capsys):
    rows = [json.loads(line) for line in _ok(capsys, "scenes", "list", "--json").splitlines()]
    names = {r["name"] for r in rows}
    assert {"kitchen_1", "bathroom_3", "house_4"} <= names
    k1 = next(r for r in rows if r["name"] == "kitchen_1")
    assert k1["category"] == "kitchen" and k1["rooms"] == 1 and k1["carriers"] >= 8 and k1["objects"] >= 12


def test_scenes_list_table_keeps_its_columns_apart(capsys):
    # the longest names (generated scenes) still leave a space before the category
    header, *rows = _ok(capsys, "scenes", "list").splitlines()
    gen = next(line for line in rows if line.startswith("gen_living_room_1"))
    assert gen.split()[:3] == ["gen_living_room_1", "living_room", "1"]
    col = header.index("category")  # every row's category starts under the header's
    assert all(line[col - 1] == " " and line[col] != " " for line in rows)


def test_render_writes_three_400px_images(capsys, tmp_path):
    _ok(capsys, "scenes", "render", "kitchen_1", "--out", str(tmp_path))
    imgs = {n: np.asarray(Image.open(tmp_path / f"{n}.png")) for n in ("rgb", "depth", "seg")}
    assert all(im.shape == (400, 400, 3) for im in imgs.values())
    assert len(np.unique(imgs["seg"].reshape(-1, 3), axis=0)) >= 8  # many distinct objects in view
    assert imgs["rgb"].std() > 10 and imgs["depth"].std() > 10


def test_render_pose_moves_the_camera(capsys, tmp_path):
    _ok(capsys, "scenes", "render", "kitchen_1", "--out", str(tmp_path / "a"))
    from hitmem_cli.sim.spec import load_scene_file, resolve_scene

    x, y, h = load_scene_file(resolve_scene("kitchen_1")).ego_spawn
    _ok(capsys, "scenes", "render", "kitchen_1", "--pose", f"{x},{y},{(h + 180) % 360}", "--out", str(tmp_path / "b"))
    a, b = (np.asarray(Image.open(tmp_path / d / "rgb.png")) for d in "ab")
    assert np.abs(a.astype(int) - b).mean() > 10


def test_export_writes_loadable_mjcf(capsys, tmp_path):
    _ok(capsys, "scenes", "export", "bedroom_2", "--out", str(tmp_path / "b.xml"))
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "b.xml"))
    assert model.ncam == 1 and model.nmocap == 2


def test_demo_moves_an_object(capsys, tmp_path):
    out = _ok(capsys, "demo", "--out", str(tmp_path))
    lines = out.splitlines()
    assert sum("ok=True" in ln for ln in lines) == 4, out
    assert "now rests on" in out and "now rests on nothing" not in out
    assert (tmp_path / "start_rgb.png").exists() and (tmp_path / "end_seg.png").exists()


def test_validate_all_shipped_scenes(capsys):
    assert "all 41 files valid" in _ok(capsys, "validate", "scenes")  # 15 rooms, 3 + 15 houses, 8 generated rooms


def test_validate_opens_every_openable(capsys):
    from hitmem_cli.sim.spec import SCENE_ROOT

    kitchen = SCENE_ROOT / "kitchen" / "kitchen_1.yaml"
    with pytest.raises(SystemExit) as e:
        main(["validate", str(kitchen)])
    err = capsys.readouterr().err
    assert e.value.code == 0 and "warning: " in err and "fridge_1: open, it cuts 13 cm into wall_2" in err
    with pytest.raises(SystemExit) as e:  # --strict: the first such problem is the file's error
        main(["validate", "--strict", str(kitchen)])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and "furniture fridge_1: open, it cuts" in err, err
