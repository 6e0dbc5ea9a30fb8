"""Every category builds; parts fit the declared size; receptacles have supported surfaces; openables move."""

from __future__ import annotations

import numpy as np
import pytest

from hitmem_cli.sim.assets import build, has_builder
from hitmem_cli.sim.furniture import WALL_HUNG
from hitmem_cli.vocabulary import (
    CARRIED_CATEGORIES,
    CARRIER_CATEGORIES,
    CATEGORIES,
    FURNITURE_CATEGORIES,
    LOOKALIKES,
    PLACEMENT,
)

BUILT = [c for c in (*FURNITURE_CATEGORIES, *CARRIED_CATEGORIES)]


def test_vocabulary_size():
    assert len(CARRIER_CATEGORIES) >= 20 and len(CARRIED_CATEGORIES) >= 40


@pytest.mark.parametrize("name", BUILT)
def test_every_category_has_a_builder(name):
    assert has_builder(name)


@pytest.mark.parametrize("name", BUILT)
def test_parts_fit_the_size_box(name):
    for scale in (1.0, 1.3):
        size = np.array(CATEGORIES[name].size_m) * ([scale, 1, 1] if CATEGORIES[name].role != "carried" else 1)
        model = build(name, size)
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        for link in model.links:
            for p in link.parts:
                m = p.to_trimesh()
                lo = np.minimum(lo, m.bounds[0] + link.pos)
                hi = np.maximum(hi, m.bounds[1] + link.pos)
        tol = np.array([0.005, 0.045, 0.005])  # handles may stick out at the front
        top = size[2]
        if name in WALL_HUNG:  # the size is the panel's; it hangs at its height on the wall
            top = WALL_HUNG[name] + size[2] / 2
        assert np.all(lo >= [-size[0] / 2, -size[1] / 2, 0] - tol), (name, lo)
        assert np.all(hi <= [size[0] / 2, size[1] / 2, top] + tol), (name, hi)


@pytest.mark.parametrize("name", [c for c in BUILT if CATEGORIES[c].receptacle])
def test_receptacle_surfaces_are_inside_and_supported(name):
    info = CATEGORIES[name]
    model = build(name)
    surfaces = model.surfaces()
    assert surfaces and any(s.kind == info.receptacle for _, s in surfaces)
    w, d, _ = info.size_m
    for link, s in surfaces:
        c = np.array(link.pos) + s.center
        assert abs(c[0]) + s.half_extent_m[0] <= w / 2 + 1e-6 and abs(c[1]) + s.half_extent_m[1] <= d / 2 + 1e-6
        tops = [p.to_trimesh().bounds[1][2] for p in link.parts if p.collide]
        assert any(abs(t - s.center[2]) < 0.003 for t in tops), (name, s.name)


@pytest.mark.parametrize("name", [c for c in BUILT if CATEGORIES[c].openable])
def test_openables_have_a_jointed_link(name):
    model = build(name)
    joints = [lk.joint for lk in model.links[1:] if lk.joint is not None]
    assert joints and all(j.kind in ("hinge", "slide") and j.open != 0 for j in joints)


def test_placement_table_names_only_receptacles_and_covers_every_carried_category():
    assert set(PLACEMENT) == set(CARRIED_CATEGORIES)
    for obj, recs in PLACEMENT.items():
        assert recs, obj
        assert all(CATEGORIES[r].receptacle for r in recs), obj
    assert "Fridge" in PLACEMENT["Apple"] and "TowelHolder" in PLACEMENT["Towel"]
    assert "Sofa" in PLACEMENT["Pillow"] and "Fridge" not in PLACEMENT["Pillow"]
    assert all(b in LOOKALIKES and a in LOOKALIKES[b] for a, bs in LOOKALIKES.items() for b in bs)


def test_unknown_category_names_the_closest():
    with pytest.raises(KeyError, match="Did you mean: Fridge"):
        build("Fridgee")
