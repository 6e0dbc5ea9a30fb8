"""Procedural houses: ``generate_house(rooms, seed)`` -> a scene YAML mapping of 2 to 8 rooms joined by doors.

The paper's scalability study (its Fig. 5) varies the number of rooms. A house here is its rooms in a fixed order
of types (living room, kitchen, bedroom, bathroom, bedroom, bathroom, bedroom, bedroom: the first ``rooms`` of
them), each drawn at a size of its type's range (``generate.ROOM_SIZE_M``) and furnished and stocked as the room
generator does (``generate._layout``, ``_objects``: the same slots, placement rules and surface search), with free
floor kept in front of every door on both sides. Two rooms stand side by side with a door in their shared wall;
three or more line the two sides of a corridor (1.5 m wide, no furniture), each with one door onto it, the rooms
shared out between the sides so the two rows are about as long. Ids are numbered across the house
(``bedroom`` 2's bed is ``bed_2``). The ego starts in the living room, the human in the kitchen. The whole house
must pass ``build_scene`` (the geometry and reachability checks ``hitmem validate`` runs: every room reachable
through its door); a room that cannot be furnished, or a house that fails, is redrawn from the same generator, so
the result depends on (rooms, seed) alone.

Like all of ``sim/`` it is ground truth: methods, memory, planning and perception must not import it.
"""

from __future__ import annotations

import zlib
from collections import Counter

import numpy as np

from ..vocabulary import CATEGORIES
from . import generate as gen
from .navigation import Rect
from .spec import SceneError

HOUSE_PLAN = ("living_room", "kitchen", "bedroom", "bathroom", "bedroom", "bathroom", "bedroom", "bedroom")
MIN_ROOMS, MAX_ROOMS = 2, len(HOUSE_PLAN)
CORRIDOR_M = 1.5
DOOR_M = 1.0
DOOR_KEEP_M = 1.0  # free floor in front of a door, inside each room it joins (as deep, and 0.4 m wider)
DOOR_END_M = 0.7  # a door's centre stays this far from the end of its wall


def _names(types: list[str]) -> list[str]:
    """Room names: the type, numbered where a type repeats (bedroom_1, bedroom_2)."""
    total, seen = Counter(types), Counter()
    out = []
    for t in types:
        seen[t] += 1
        out.append(t if total[t] == 1 else f"{t}_{seen[t]}")
    return out


def _sizes(types: list[str], rng) -> list[tuple[float, float]]:
    out = []
    for t in types:
        widths, (d0, d1) = gen.ROOM_SIZE_M[t]
        out.append((float(gen._choice(rng, widths)), float(gen._choice(rng, np.arange(d0, d1 + 1e-9, 0.25)))))
    return out


def _door_along(lo: float, hi: float, rng) -> float:
    """A door centre on a wall from lo to hi (multiples of 0.25 m, DOOR_END_M from either end)."""
    a, b = np.ceil((lo + DOOR_END_M) * 4) / 4, np.floor((hi - DOOR_END_M) * 4) / 4
    return float(gen._choice(rng, np.arange(a, b + 1e-9, 0.25)))


def _arrange(types: list[str], sizes, rng):
    """Room rectangles, the corridor's (or None) and the doors as (x, y, axis of the wall, rooms it joins)."""
    if len(types) == 2:
        (w0, d0), (w1, d1) = sizes
        rects = [Rect(0.0, 0.0, w0, d0), Rect(w0, 0.0, w0 + w1, d1)]
        return rects, None, [(w0, _door_along(0.0, min(d0, d1), rng), "y", (0, 1))]
    south, north, lengths = [], [], [0.0, 0.0]
    for i, (w, _) in enumerate(sizes):  # each room to the shorter row (the living room first, to the south)
        row = 0 if lengths[0] <= lengths[1] else 1
        (south if row == 0 else north).append(i)
        lengths[row] += w
    y0 = max(sizes[i][1] for i in south)
    y1 = y0 + CORRIDOR_M
    rects: list[Rect | None] = [None] * len(types)
    doors = []
    for row, ids in ((0, south), (1, north)):
        x = 0.0
        for i in ids:
            w, d = sizes[i]
            rects[i] = Rect(x, y0 - d, x + w, y0) if row == 0 else Rect(x, y1, x + w, y1 + d)
            doors.append((_door_along(x, x + w, rng), y0 if row == 0 else y1, "x", (i, len(types))))
            x += w
    corridor = Rect(0.0, y0, max(lengths), y1)
    return rects, corridor, doors


def _keep_out(rect: Rect, door) -> Rect | None:
    """The free floor a door needs inside ``rect`` (None when the door is not on its walls)."""
    x, y, axis, _ = door
    half = DOOR_M / 2 + 0.2
    if axis == "x":  # the door is in a wall running along x, at height y
        if not rect.xmin < x < rect.xmax:
            return None
        if abs(y - rect.ymin) < 1e-6:
            return Rect(x - half, rect.ymin, x + half, rect.ymin + DOOR_KEEP_M)
        if abs(y - rect.ymax) < 1e-6:
            return Rect(x - half, rect.ymax - DOOR_KEEP_M, x + half, rect.ymax)
        return None
    if not rect.ymin < y < rect.ymax:
        return None
    if abs(x - rect.xmin) < 1e-6:
        return Rect(rect.xmin, y - half, rect.xmin + DOOR_KEEP_M, y + half)
    if abs(x - rect.xmax) < 1e-6:
        return Rect(rect.xmax - DOOR_KEEP_M, y - half, rect.xmax, y + half)
    return None


def _furnish(rtype: str, rect: Rect, keep: list[Rect], rng):
    """(furniture, objects, layout) of one room, or None when no draw fits (then the house is redrawn)."""
    for _ in range(gen.MAX_DRAWS):
        lay = gen._layout(rtype, rect, rng, keep_out=keep)
        if lay is None or gen._walkable(rect, lay.blocks) is None:
            continue
        furniture, _ = gen._furniture(lay)
        if sum(CATEGORIES[f["category"]].role == "carrier" for f in furniture) < gen.MIN_CARRIERS:
            continue
        objects = gen._objects(rtype, furniture, rng)
        if objects is not None:
            return furniture, objects, lay
    return None


def _renumber(furniture: list[dict], objects: list[dict], counts: Counter) -> None:
    """Ids numbered across the house, in place: ``counts`` holds the stems used by the rooms before."""
    new = {}
    for item in furniture + objects:
        stem = item["id"].rsplit("_", 1)[0]
        counts[stem] += 1
        new[item["id"]] = f"{stem}_{counts[stem]}"
    for item in furniture + objects:
        item["id"] = new[item["id"]]
        for key in ("on", "in"):
            if key in item:
                item[key] = new[item[key]]


def _draw(n: int, seed: int, name: str, rng) -> dict | None:
    types = list(HOUSE_PLAN[:n])
    names = _names(types)
    rects, corridor, doors = _arrange(types, _sizes(types, rng), rng)
    hall = int(corridor is not None)  # a 2-room house has none
    all_rects = rects + [corridor] * hall
    furniture, objects, layouts, counts = [], [], {}, Counter()
    for i, (rtype, rect) in enumerate(zip(types, rects, strict=True)):
        keep = [k for d in doors if i in d[3] and (k := _keep_out(rect, d)) is not None]
        got = _furnish(rtype, rect, keep, rng)
        if got is None:
            return None
        f, o, lay = got
        _renumber(f, o, counts)
        furniture += f
        objects += o
        layouts[rtype] = layouts.get(rtype) or (rect, lay, f)
    rooms = [{"name": nm, "type": t, "min": [gen._r(r.xmin), gen._r(r.ymin)], "max": [gen._r(r.xmax), gen._r(r.ymax)]}
             for nm, t, r in zip(names + ["corridor"] * hall, types + ["corridor"] * hall, all_rects, strict=True)]
    spawns = []
    for rtype, k in (("living_room", 0), ("kitchen", 1)):
        rect, lay, f = layouts[rtype]
        spawns.append(gen._spawns(gen._walkable(rect, lay.blocks), f, rng)[k])
    lights = []
    for r in all_rects:
        w, h = r.xmax - r.xmin, r.ymax - r.ymin
        along_x = w >= h
        k = max(1, int(round((w if along_x else h) / 3.0)))
        for j in range(k):
            t = (j + 0.5) / k
            lights.append({"pos": [gen._r(r.xmin + (t * w if along_x else w / 2)),
                                   gen._r(r.ymin + (h / 2 if along_x else t * h)), 2.3]})
    area = sum((r.xmax - r.xmin) * (r.ymax - r.ymin) for r in all_rects)
    plan = ("side by side, a door between them" if corridor is None else
            f"along a {corridor.xmax - corridor.xmin:g} x {CORRIDOR_M:g} m corridor, one door each")
    desc = (f"Generated house of {n} rooms, {area:.0f} m2 (hitmem scenes generate house --rooms {n} --seed {seed}): "
            + ", ".join(f"{nm.replace('_', ' ')} {r.xmax - r.xmin:g} x {r.ymax - r.ymin:g} m"
                        for nm, r in zip(names, rects, strict=True)) + f"; {plan}.")
    return {"name": name, "category": "house", "description": desc, "rooms": rooms,
            "doors": [{"at": [gen._r(x), gen._r(y)], "width_m": DOOR_M} for x, y, _, _ in doors],
            "furniture": furniture, "objects": objects, "lights": lights,
            "ego_spawn": spawns[0], "human_spawn": spawns[1]}


def check_rooms(rooms) -> int:
    """``--rooms``, checked (SceneError, one line, otherwise)."""
    if isinstance(rooms, bool) or not isinstance(rooms, (int, np.integer)) or not MIN_ROOMS <= rooms <= MAX_ROOMS:
        raise SceneError(f"scenes generate house: --rooms: a house has {MIN_ROOMS} to {MAX_ROOMS} rooms, got {rooms!r}")
    return int(rooms)


def generate_house(rooms: int, seed: int, *, name: str | None = None) -> dict:
    """A house scene mapping (as a scene YAML holds it), a pure function of (rooms, seed); ``name`` defaults to
    ``gen_house_<rooms>r_<seed>``. Bad arguments raise SceneError (one line)."""
    n = check_rooms(rooms)
    gen.check_seed(seed, "scenes generate house")
    name = name or f"gen_house_{n}r_{seed}"
    rng = np.random.default_rng([zlib.crc32(b"house"), n, int(seed)])
    return gen.first_valid(lambda: _draw(n, int(seed), name, rng), name, f"house of {n} rooms for seed {seed}")


def write_house(rooms: int, seed: int, out):
    """``hitmem scenes generate house``: the house named after the file, written to ``out`` (a .yaml path)."""
    return gen.write_generated(out, lambda name: generate_house(rooms, seed, name=name))


__all__ = ["generate_house", "write_house", "HOUSE_PLAN", "MIN_ROOMS", "MAX_ROOMS"]
