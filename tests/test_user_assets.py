"""Users' own MJCF furniture (issue 23): a small hinged cabinet with a shelf, written here, in a scene: it compiles
into the composed model, opens, takes an object inside, renders; and bad assets give one line naming the file."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import trimesh

from hitmem_cli.sim.scene import build_scene
from hitmem_cli.sim.spec import SceneError, load_scene_file

# MJCF's defaults: angles in degrees. Origin at the centre of the footprint on the floor, front at -y.
CABINET = """<mujoco model="my_cabinet">
  <default><geom rgba="0.55 0.4 0.3 1"/></default>
  <asset><mesh name="knob" file="knob.stl"/></asset>
  <worldbody>
    <geom name="bottom" type="box" size="0.4 0.25 0.02" pos="0 0 0.02"/>
    <geom name="top" type="box" size="0.4 0.25 0.02" pos="0 0 0.88"/>
    <geom name="back" type="box" size="0.4 0.01 0.43" pos="0 0.24 0.45"/>
    <geom name="left" type="box" size="0.01 0.25 0.43" pos="-0.39 0 0.45"/>
    <geom name="right" type="box" size="0.01 0.25 0.43" pos="0.39 0 0.45"/>
    <geom name="shelf" type="box" size="0.38 0.23 0.01" pos="0 0 0.45"/>
    <site name="surface_shelf" type="box" size="0.34 0.19 0.2" pos="0 0 0.66"/>
    <site name="surface_floor" type="box" size="0.34 0.19 0.2" pos="0 0 0.24"/>
    <site name="handle_mark" type="sphere" size="0.01" pos="0.3 -0.26 0.5"/>
    <body name="door" pos="-0.4 -0.25 0">
      <joint name="door_hinge" type="hinge" axis="0 0 1" range="-100 0"/>
      <geom name="panel" type="box" size="0.4 0.01 0.44" pos="0.4 -0.01 0.45" rgba="0.7 0.55 0.4 1"/>
      <geom name="knob" type="mesh" mesh="knob" pos="0.7 -0.03 0.5" rgba="0.8 0.8 0.8 1"/>
    </body>
  </worldbody>
</mujoco>
"""

SCENE = """name: {name}
category: kitchen
rooms:
  - {{name: kitchen, type: kitchen, min: [0, 0], max: [4, 3]}}
furniture:
  - {{id: table_1, category: DiningTable, pos: [2.0, 1.5]}}
  - {{id: my_cabinet_1, category: Cabinet, asset: {asset}, pos: [0.75, 2.65]{extra}}}
objects:
  - {{id: cup_1, category: Cup, in: my_cabinet_1, surface: shelf}}
  - {{id: bowl_1, category: Bowl, on: table_1}}
ego_spawn: [0.5, 0.5, 0]
human_spawn: [3.5, 0.5, 180]
"""


def _scene(tmp_path, cabinet: str = CABINET, name: str = "my_room", asset: str = "cabinet.xml", extra: str = ""):
    (tmp_path / "assets").mkdir(exist_ok=True)
    (tmp_path / "assets" / "cabinet.xml").write_text(cabinet)
    trimesh.creation.box(extents=[0.04, 0.04, 0.04]).export(tmp_path / "assets" / "knob.stl")  # a mesh file
    path = tmp_path / f"{name}.yaml"
    path.write_text(SCENE.format(name=name, asset=f"assets/{asset}", extra=extra))
    return path


@pytest.fixture(scope="module")
def user_scene(tmp_path_factory):
    return build_scene(load_scene_file(_scene(tmp_path_factory.mktemp("user_asset"))))


def test_a_user_cabinet_is_in_the_catalog_with_its_door_and_shelves(user_scene):
    entry = user_scene.catalog["my_cabinet_1"]
    assert entry.category == "Cabinet" and entry.body == "my_cabinet_1/"
    assert entry.joints == [("my_cabinet_1/door_hinge", pytest.approx(np.radians(-100)), "my_cabinet_1/door")]
    assert {(s.name, s.kind) for s in entry.surfaces} == {("shelf", "in"), ("floor", "in")}
    shelf = next(s for s in entry.surfaces if s.name == "shelf")
    assert shelf.center == pytest.approx((0, 0, 0.46)) and shelf.half_extent_m == pytest.approx((0.34, 0.19))
    assert entry.size_m == pytest.approx((0.8, 0.55, 0.9), abs=0.011)  # the door and its knob stand 5 cm proud
    model = user_scene.model
    assert model.jnt_range[model.joint("my_cabinet_1/door_hinge").id] == pytest.approx(np.radians([-100, 0]))
    # every geom of the asset (carcass, shelf, door panel) belongs to the cabinet
    assert len(entry.geoms) == 8 and {model.geom(g).name for g in entry.geoms} >= {"my_cabinet_1/panel",
                                                                                  "my_cabinet_1/knob"}


def test_a_scene_with_a_user_asset_exports_with_its_meshes(user_scene, tmp_path):
    import mujoco

    from hitmem_cli.scenes_cmd import export_scene

    path = export_scene(user_scene.spec.source, tmp_path / "mine.xml")
    model = mujoco.MjModel.from_xml_path(str(path))  # what MuJoCo's viewer opens
    assert (model.nbody, model.ngeom, model.nmesh) == (user_scene.model.nbody, user_scene.model.ngeom,
                                                       user_scene.model.nmesh)
    assert model.mesh("my_cabinet_1/knob").id >= 0
    assert any(p.suffix == ".stl" for p in (tmp_path / "mine_assets").iterdir())


def test_a_user_cabinet_opens_takes_an_object_inside_and_renders(user_scene):
    from hitmem_cli.sim.actions import Action
    from hitmem_cli.sim.env import DynaEnv

    def labels(obs):
        return {obs.labels[i] for i in np.unique(obs.seg) if i >= 0}

    def act(name, obj):
        obs, *_ = env.step(Action(name, object_id=obj), privileged=True)
        assert obs.last_success, (name, obs.last_reason)
        return obs

    with DynaEnv(user_scene, render_rgb=True) as env:
        closed, _ = env.reset(options={"ego_pose": (0.75, 1.25, 90, 30)})
        w = env.world
        assert w.support_of("cup_1") == ("my_cabinet_1", "shelf")
        assert w.enclosing_closed("cup_1") == "my_cabinet_1"  # behind the closed door
        assert "Cabinet" in labels(closed) and "Cup" not in labels(closed) and closed.rgb.shape == (400, 400, 3)
        opened = act("OpenObject", "my_cabinet_1")
        assert w.is_open("my_cabinet_1") and "Cup" in labels(opened)  # seen through the open door
        act("PickupObject", "cup_1")
        assert w.held_by("ego") == "cup_1"
        act("PutObject", "my_cabinet_1")  # back inside, on a free spot of a shelf
        assert w.support_of("cup_1")[0] == "my_cabinet_1"
        act("CloseObject", "my_cabinet_1")
        assert w.enclosing_closed("cup_1") == "my_cabinet_1"


def _error(tmp_path, **kw) -> str:
    with pytest.raises(SceneError) as e:
        build_scene(load_scene_file(_scene(tmp_path, **kw)))
    text = str(e.value)
    assert "\n" not in text
    return text


def test_bad_user_assets_give_one_line_naming_the_file(tmp_path):
    where = f"{tmp_path / 'my_room.yaml'}: furniture[1] (my_cabinet_1).asset"
    text = _error(tmp_path, asset="missing.xml")
    assert text.startswith(where) and "no such file" in text and "missing.xml" in text
    assert "not a loadable MJCF model" in _error(tmp_path, cabinet="<mujoco><worldbody><geom")
    assert "surfaces: no site 'surface_top'" in _error(tmp_path, extra=", surfaces: [surface_top]")
    assert "joints: no joint 'lid'" in _error(tmp_path, extra=", joints: {lid: 1.0}")
    stuck = CABINET.replace('range="-100 0"', 'range="10 100"')
    assert "joint 'door_hinge' does not open: its range [0.174533, 1.74533] must contain 0" in \
        _error(tmp_path, cabinet=stuck)
    off = CABINET.replace('<worldbody>', '<worldbody><body name="offset" pos="0.5 0 0">').replace('</worldbody>',
                                                                                   '</body></worldbody>')
    assert "its footprint is centred at (0.500, " in _error(tmp_path, cabinet=off)
    doorless = CABINET[:CABINET.index('    <body name="door"')] + "  </worldbody>\n</mujoco>\n"
    assert "Cabinet opens: give the asset a named hinge or slide joint" in _error(tmp_path, cabinet=doorless)
    assert "a user asset's size is its model's" in _error(tmp_path, extra=", size_m: [1, 1, 1]")


def test_hitmem_validate_reports_a_bad_asset_in_one_line_with_exit_2(tmp_path):
    path = _scene(tmp_path, extra=", surfaces: [surface_top]")
    out = subprocess.run([sys.executable, "-m", "hitmem_cli.cli", "validate", str(path)], capture_output=True,
                         text=True, timeout=300)
    assert out.returncode == 2
    assert "surfaces: no site 'surface_top' (the asset's named sites: ['handle_mark', 'surface_floor', " \
           "'surface_shelf'])" in out.stdout + out.stderr


@pytest.mark.parametrize("compiler", ["", '<compiler angle="degree" eulerseq="ZYX"/>',
                                      '<compiler angle="radian"/>'])
def test_an_asset_in_degrees_is_the_same_model_in_the_scene_s_radians(tmp_path, compiler):
    """MuJoCo's own compile of the file and the loader's (in radians): the same joint ranges and frames."""
    import mujoco

    from hitmem_cli.sim.spec import FurnitureSpec
    from hitmem_cli.sim.user_assets import load_user_asset

    k = 1.0 if "radian" in compiler else 180 / np.pi  # the same angles in the file's unit
    xml = CABINET
    for old, new in (("<default>", f"{compiler}<default>"),
                     ('range="-100 0"', f'range="{-1.2 * k} 0" ref="{0.1 * k}"'),
                     ('pos="-0.4 -0.25 0">', f'pos="-0.4 -0.25 0" euler="0 0 {0.02 * k}">'),
                     ('name="shelf" type="box"', f'name="shelf" euler="{0.05 * k} {0.02 * k} {0.03 * k}" type="box"'),
                     ('name="top" type="box"', f'name="top" axisangle="1 1 0 {0.03 * k}" type="box"')):
        assert old in xml
        xml = xml.replace(old, new)
    path = _scene(tmp_path, cabinet=xml).parent / "assets" / "cabinet.xml"
    theirs = mujoco.MjModel.from_xml_path(str(path))
    f = FurnitureSpec(id="cab_1", category="Cabinet", pos=(0, 0), asset=str(path))
    root = load_user_asset(str(tmp_path / "s.yaml"), 0, f).root
    ours = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    assert ours.jnt_range == pytest.approx(theirs.jnt_range) and ours.qpos0 == pytest.approx(theirs.qpos0)
    assert ours.body_quat == pytest.approx(theirs.body_quat) and ours.geom_quat == pytest.approx(theirs.geom_quat)
    assert theirs.jnt_range[0][0] == pytest.approx(-1.2)


def test_an_unnamed_body_without_joints_or_sites_is_fine(tmp_path):
    plinth = CABINET.replace('<worldbody>', '<worldbody>\n    <body pos="0 0 0"><geom type="box" size="0.38 0.2 0.01" '
                                            'pos="0 0 0.01"/></body>')
    scene = build_scene(load_scene_file(_scene(tmp_path, cabinet=plinth)))
    assert len(scene.catalog["my_cabinet_1"].geoms) == 9  # the plinth's geom belongs to the cabinet too
