"""The procedural house generator (issue 20): 2-8 rooms joined by doors, furnished as the room generator does,
deterministic, valid as ``hitmem validate`` checks (every room reachable through its door)."""

from __future__ import annotations

import re
from collections import Counter

import pytest

from hitmem_cli.cli import main
from hitmem_cli.errors import HitmemError
from hitmem_cli.sim.assets import build
from hitmem_cli.sim.generate import MIN_CARRIERS, scene_yaml
from hitmem_cli.sim.house import HOUSE_PLAN, _keep_out, generate_house
from hitmem_cli.sim.navigation import Rect
from hitmem_cli.sim.scene import build_scene, footprint, room_at
from hitmem_cli.sim.spec import load_scene_file, parse_scene, scene_files
from hitmem_cli.vocabulary import CATEGORIES


@pytest.fixture(scope="module")
def three():
    return generate_house(3, 4)


def test_same_seed_same_house_other_seed_other_house(three):
    assert generate_house(3, 4) == three
    assert scene_yaml(generate_house(3, 5)) != scene_yaml(three)


@pytest.mark.parametrize("n", [2, 3])
def test_a_house_compiles_and_every_room_is_reachable_through_its_door(n, three):
    data = three if n == 3 else generate_house(n, 0)
    spec = parse_scene(data, "<house>")
    scene = build_scene(spec)
    free = scene.grid.free_cells()
    assert len(scene.grid.reachable(free[0])) == len(free)  # one connected floor, doors included
    types = [r["type"] for r in data["rooms"]]
    assert Counter(t for t in types if t != "corridor") == Counter(HOUSE_PLAN[:n])
    assert ("corridor" in types) == (n >= 3) and len(data["doors"]) == (1 if n == 2 else n)
    rooms_of = {}
    for f in data["furniture"]:
        rooms_of.setdefault(room_at(spec, *f["pos"]), []).append(f)
    for r in data["rooms"]:  # every room furnished as a generated room is, the corridor left free
        carriers = [f for f in rooms_of.get(r["name"], []) if CATEGORIES[f["category"]].role == "carrier"]
        assert len(carriers) >= (0 if r["type"] == "corridor" else MIN_CARRIERS), r["name"]
    ids = [x["id"] for x in data["furniture"] + data["objects"]]
    assert len(ids) == len(set(ids))  # numbered across the house
    assert room_at(spec, *data["ego_spawn"][:2]) == "living_room"
    assert room_at(spec, *data["human_spawn"][:2]) == "kitchen"


def test_no_furniture_stands_in_front_of_a_door(three):
    rooms = [Rect(*r["min"], *r["max"]) for r in three["rooms"]]
    keeps = [k for d in three["doors"] for r in rooms
             if (k := _keep_out(r, (*d["at"], "x", ()))) is not None]  # along a corridor: doors in walls along x
    assert len(keeps) == 2 * len(three["doors"])  # both sides of every door
    for f in three["furniture"]:
        fp = footprint(f["pos"], build(f["category"], f.get("size_m")).size_m, f["yaw_deg"])
        for k in keeps:
            assert not (fp.xmin < k.xmax and k.xmin < fp.xmax and fp.ymin < k.ymax and k.ymin < fp.ymax), f["id"]


def test_the_command_writes_a_house_named_after_the_file(tmp_path, capsys):
    out = tmp_path / "my_house.yaml"
    with pytest.raises(SystemExit) as e:
        main(["scenes", "generate", "house", "--rooms", "2", "--seed", "3", "--out", str(out)])
    assert e.value.code == 0 and capsys.readouterr().out.strip() == str(out)
    spec = load_scene_file(out)
    assert spec.name == "my_house" and spec.category == "house" and len(spec.rooms) == 2 and len(spec.doors) == 1
    assert "hitmem scenes generate house --rooms 2 --seed 3" in spec.description
    assert out.read_text() == scene_yaml(generate_house(2, 3, name="my_house"))


@pytest.mark.parametrize("name", ["house_2r_1", "house_6r_0"])
def test_the_committed_house_set_is_what_the_generator_writes(name):
    """scenes/houses/house_<N>r_<seed>.yaml is ``hitmem scenes generate house --rooms N --seed S`` (same seed, same
    file); two of the fifteen, the 6-room one because a larger house redraws more."""
    n, seed = (int(x) for x in re.fullmatch(r"house_(\d+)r_(\d+)", name).groups())
    assert scene_files()[name].read_text() == scene_yaml(generate_house(n, seed, name=name))


@pytest.mark.parametrize("argv, match", [
    (["house", "--rooms", "0"], "--rooms: a house has 2 to 8 rooms, got 0"),
    (["house", "--rooms", "100"], "--rooms: a house has 2 to 8 rooms, got 100"),
    (["house"], "--rooms: required"),
    (["castle", "--rooms", "3"], "unknown 'castle'"),
    (["hous"], "Did you mean: house?"),
    (["kitchen", "--rooms", "3"], "--rooms: only for a house"),
    (["house", "--rooms", "3", "--size", "4,4"], "--size"),
])
def test_bad_input_to_the_generator_is_one_line_and_exit_2(tmp_path, capsys, argv, match):
    with pytest.raises(SystemExit) as e:
        main(["scenes", "generate", *argv, "--seed", "1", "--out", str(tmp_path / "h.yaml")])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and match in err, err
    assert not (tmp_path / "h.yaml").exists()


@pytest.mark.parametrize("rooms", [1, 9, True, "3"])
def test_generate_house_rejects_bad_room_counts(rooms):
    with pytest.raises(HitmemError, match="--rooms"):
        generate_house(rooms, 0)
