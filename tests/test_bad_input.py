"""Bad scene files and arguments: one line naming the file and the field, exit code 2, no traceback."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from hitmem_cli.cli import main

TINY = Path(__file__).parent / "data" / "tiny_room.yaml"


def _run(capsys, *argv):
    with pytest.raises(SystemExit) as e:
        main(list(argv))
    err = capsys.readouterr().err.strip()
    return e.value.code, err


def _variant(tmp_path, name="tiny_room", **edits):
    data = yaml.safe_load(TINY.read_text().replace(" on:", " 'on':"))
    for key, fn in edits.items():
        fn(data[key])
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _assert_one_line(code, err, *needles):
    assert code == 2
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    for n in needles:
        assert n in err, err


def test_valid_file_passes(capsys):
    code, _ = _run(capsys, "validate", str(TINY))
    assert code == 0


def test_malformed_yaml(tmp_path, capsys):
    p = tmp_path / "broken.yaml"
    p.write_text("name: broken\nrooms: [\n  - {name: a\n")
    _assert_one_line(*_run(capsys, "validate", str(p)), str(p), "malformed YAML")


def test_unknown_category_suggests_the_right_one(tmp_path, capsys):
    p = _variant(tmp_path, furniture=lambda f: f[0].update(category="DinningTable"))
    _assert_one_line(*_run(capsys, "validate", str(p)), str(p), "furniture[0].category", "Did you mean: DiningTable")


def test_furniture_overlapping_a_wall(tmp_path, capsys):
    p = _variant(tmp_path, furniture=lambda f: f[1].update(pos=[0.75, 2.9]))
    _assert_one_line(*_run(capsys, "validate", str(p)), str(p), "furniture[1] (cabinet_1).pos", "wall")


def test_furniture_overlapping_furniture(tmp_path, capsys):
    p = _variant(tmp_path, furniture=lambda f: f[1].update(pos=[1.5, 1.9]))
    _assert_one_line(*_run(capsys, "validate", str(p)), str(p), "furniture[1] (cabinet_1).pos", "table_1")


def test_object_on_a_non_receptacle(tmp_path, capsys):
    p = _variant(tmp_path, objects=lambda o: o[0].update(on="tv_1"))
    _assert_one_line(*_run(capsys, "validate", str(p)), str(p), "objects[0].on", "not a receptacle")


def test_incompatible_placement(tmp_path, capsys):
    p = _variant(tmp_path, objects=lambda o: o[2].update(category="Pillow"))
    _assert_one_line(*_run(capsys, "validate", str(p)), "objects[2].in", "Pillow cannot be placed in Cabinet")


def test_unknown_field_and_wrong_type(tmp_path, capsys):
    p = _variant(tmp_path, furniture=lambda f: f[0].update(colour="red"))
    _assert_one_line(*_run(capsys, "validate", str(p)), "furniture[0].colour")
    p = _variant(tmp_path, rooms=lambda r: r[0].update(min="zero"))
    _assert_one_line(*_run(capsys, "validate", str(p)), "rooms[0].min")


def test_spawn_inside_furniture(tmp_path, capsys):
    data = yaml.safe_load(TINY.read_text().replace(" on:", " 'on':"))
    data["ego_spawn"] = [2.0, 1.5, 0]
    p = tmp_path / "tiny_room.yaml"
    p.write_text(yaml.safe_dump(data))
    _assert_one_line(*_run(capsys, "validate", str(p)), "ego_spawn", "blocked")


def test_name_must_match_the_file(tmp_path, capsys):
    p = _variant(tmp_path, name="other_name")
    _assert_one_line(*_run(capsys, "validate", str(p)), "name", "other_name")


def test_unknown_scene_name(capsys, tmp_path):
    _assert_one_line(*_run(capsys, "scenes", "render", "kitchen_9", "--out", str(tmp_path)), "unknown scene",
                     "Did you mean")
    assert not any(tmp_path.iterdir())


def test_unreachable_render_pose(capsys, tmp_path):
    _assert_one_line(*_run(capsys, "scenes", "render", str(TINY), "--pose", "2,1.5,0", "--out", str(tmp_path)),
                     "--pose", "not a free grid point")
    _assert_one_line(*_run(capsys, "scenes", "render", str(TINY), "--pose", "1,1,45", "--out", str(tmp_path)),
                     "--pose", "multiple of 90")


def test_missing_path(capsys, tmp_path):
    _assert_one_line(*_run(capsys, "validate", str(tmp_path / "nope.yaml")), "no such file")
