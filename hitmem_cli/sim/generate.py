"""Procedural room scenes: ``generate_scene(category, seed)`` -> a scene YAML mapping (the paper's unseen scenes).

Table 5 of the paper tests zero-shot generalization on scenes no method was tuned on. This module draws such a
room for one of the four room categories from a seeded ``numpy.random.Generator``: a rectangle whose width is an
odd multiple of 0.25 m (no hand-written room has one, so no generated room shares a hand-written room's size),
that category's typical carriers as groups (a counter with its microwave, a bed between its side tables, a sofa
facing its TV stand with a coffee table in front, a dining table with chairs) placed along the walls, back to the
wall, and in the middle, each keeping free floor in front of it (all round in the middle) that no other furniture
may take. The walkable 0.25 m grid must form one connected region. Carried objects go on or in receptacles that
the vocabulary's placement rules allow, onto free spots found with the compiler's own surface search, spread over
the carriers, one inside a small receptacle (an apple in a bowl). A draw that breaks any rule, or that
``build_scene`` rejects (the same geometry and reachability checks ``hitmem validate`` runs), is redrawn from the
same generator, so the result depends on (category, seed) alone.

It imports the vocabulary, the asset builders and the scene compiler. Like all of ``sim/`` it is ground truth:
methods, memory, planning and perception must not import it.
"""

from __future__ import annotations

import json
import zlib
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..vocabulary import CATEGORIES, can_place, suggest
from .assets import build
from .navigation import OccupancyGrid, Rect
from .scene import AGENT_RADIUS_M, _free_spot, build_scene, footprint, half_extents
from .spec import ROOM_TYPES, SceneError, parse_scene

WALL_GAP_M = 0.06  # from the wall line to a piece's back (the wall's half thickness plus 1 cm)
STEP_M = 0.05  # layout lattice
MAX_DRAWS = 60
MIN_CARRIERS, MIN_OBJECTS = 8, 12
# room width (x) choices, odd multiples of 0.25 m; depth (y) range, multiples of 0.25 m
ROOM_SIZE_M = {"kitchen": ((4.25, 4.75, 5.25, 5.75, 6.25), (3.75, 5.0)),
               "living_room": ((4.75, 5.25, 5.75, 6.25, 6.75), (4.0, 5.5)),
               "bedroom": ((4.25, 4.75, 5.25, 5.75), (3.75, 5.0)),
               "bathroom": ((3.25, 3.75, 4.25), (2.75, 3.5))}
CARRIED_POOL = {
    "kitchen": ("Apple Bread Egg Tomato Potato Lettuce Bowl Cup Mug Plate Pot Pan Kettle Knife ButterKnife Fork "
                "Spoon Spatula SaltShaker PepperShaker DishSponge"),
    "living_room": "Box RemoteControl Laptop Pillow KeyChain CreditCard Vase Watch Newspaper Statue Book Candle "
                   "TissueBox CellPhone CD",
    "bedroom": "Book AlarmClock CellPhone Pen Pencil CD BasketBall TeddyBear BaseballBat Pillow Laptop Box KeyChain "
               "Watch Cloth CreditCard",
    "bathroom": "ToiletPaper SoapBar SoapBottle Towel HandTowel SprayBottle Candle Cloth TissueBox",
}
NO_START = ("GarbageCan",)  # nothing starts in the bin
_ID_STEM = {"StoveBurner": "stove"}  # as the hand-written scenes name them
_WALLS = (0, 90, 180, 270)  # a wall by the yaw of a piece backed onto it: north, west, south, east


@dataclass(frozen=True)
class Piece:
    """One item of a group, in the group frame: x along its front, y towards its back (the wall), metres."""

    category: str
    at: tuple[float, float] = (0.0, 0.0)
    yaw_deg: int = 0  # in the group frame: 0 faces the group's front (-y)
    size_m: tuple[float, float, float] | None = None
    on: int | None = None  # index of the piece it stands on (a microwave on its counter)


@dataclass(frozen=True)
class Group:
    """Furniture placed as one: ``front_m`` of floor kept free in front of it (all round in the middle)."""

    label: str
    pieces: tuple[Piece, ...]
    front_m: float = 0.7


@dataclass(frozen=True)
class Slot:
    """A group a category's rooms may hold: drawn with probability ``p``; ``required`` ones must fit; ``face``
    names an earlier slot this one faces (a sofa its TV stand); ``unit``: a kitchen base unit, which prefers the
    walls other units stand on (counter runs)."""

    make: Callable[[np.random.Generator], Group]
    where: str = "wall"  # wall | middle | either
    p: float = 1.0
    required: bool = True
    face: str | None = None
    unit: bool = False
    name: str = ""


def _choice(rng, seq):
    return seq[int(rng.integers(len(seq)))]


def _one(category, size=None, front=0.7, label=None):
    return lambda rng: Group(label or CATEGORIES[category].text, (Piece(category, size_m=size),), front)


def _unit(category, widths, depth=0.65, height=0.92, front=0.8, on=None):
    """A kitchen base unit of a drawn width, optionally with an appliance standing on its top."""
    def make(rng):
        w = float(_choice(rng, widths))
        pieces = [Piece(category, size_m=(w, depth, height))]
        label = CATEGORIES[category].text
        if on is not None:
            dx = (w / 2 - (0.3 if on == "Microwave" else 0.2)) * _choice(rng, (-1, 1))
            pieces.append(Piece(on, at=(round(dx, 3), 0.07), on=0))
            label += f" with a {CATEGORIES[on].text}"
        return Group(label, tuple(pieces), front)
    return make


def _dining(rng):
    w, d = float(_choice(rng, (1.2, 1.4, 1.6))), float(_choice(rng, (0.8, 0.9)))
    off = d / 2 + 0.28
    seats = [(-w / 4, -off, 180), (w / 4, -off, 180), (-w / 4, off, 0), (w / 4, off, 0)]
    n = int(rng.integers(2, 5))
    chosen = [seats[i] for i in sorted(rng.choice(4, n, replace=False))]
    pieces = [Piece("DiningTable", size_m=(w, d, 0.76))] + [Piece("Chair", (x, y), yaw) for x, y, yaw in chosen]
    return Group(f"dining table with {n} chairs", tuple(pieces), 0.65)


def _sofa(rng):
    w = float(_choice(rng, (1.8, 2.0, 2.2)))
    pieces = [Piece("Sofa", size_m=(w, 0.9, 0.85)), Piece("CoffeeTable", (0.0, -1.5))]
    sides = _choice(rng, ((-1,), (1,), (-1, 1)))
    pieces += [Piece("SideTable", (s * (w / 2 + 0.3), 0.2)) for s in sides]
    return Group(f"sofa with a coffee table and {len(sides)} side table{'s' * (len(sides) > 1)}", tuple(pieces), 0.7)


def _tv(rng):
    w = float(_choice(rng, (1.2, 1.4, 1.6)))
    return Group("tv stand with a television", (Piece("TVStand", size_m=(w, 0.45, 0.55)),
                                                Piece("Television", (0.0, 0.1), on=0)), 0.9)


def _bed(rng):
    w, d = _choice(rng, ((1.4, 2.0), (1.6, 2.05), (1.8, 2.1)))
    pieces = [Piece("Bed", size_m=(w, d, 0.55))]
    pieces += [Piece("SideTable", (s * (w / 2 + 0.3), d / 2 - 0.25)) for s in (-1, 1)]
    return Group("bed between two side tables", tuple(pieces), 0.7)


def _desk(rng):
    w, d = float(_choice(rng, (1.1, 1.2, 1.3))), float(_choice(rng, (0.6, 0.65)))
    return Group("desk with a chair", (Piece("Desk", size_m=(w, d, 0.75)), Piece("Chair", (0.0, -(d / 2 + 0.27)),
                                                                                   180)), 0.7)


SLOTS = {
    "kitchen": [
        Slot(_one("Fridge", front=0.9), unit=True),
        Slot(_unit("Sink", (0.8, 0.9)), unit=True),
        Slot(_unit("StoveBurner", (0.76,)), unit=True),
        Slot(_unit("CounterTop", (1.2, 1.4, 1.6), on="Microwave"), unit=True),
        Slot(_unit("CounterTop", (1.0, 1.2), on="CoffeeMachine"), unit=True),
        Slot(_unit("Cabinet", (0.8,)), unit=True),
        Slot(_unit("Drawer", (0.5, 0.6)), unit=True),
        Slot(_dining, where="middle", required=False),
        Slot(_one("Shelf", (0.9, 0.35, 1.6)), p=0.7, required=False),
        Slot(_unit("CounterTop", (0.8, 1.0)), p=0.5, required=False, unit=True),
        Slot(_one("GarbageCan", front=0.5), p=0.8, required=False),
    ],
    "living_room": [
        Slot(_tv, name="tv"),
        Slot(_sofa, where="either", face="tv"),
        Slot(_one("ArmChair")),
        Slot(_one("Shelf", (0.9, 0.35, 1.6))),
        Slot(_one("Cabinet", (0.8, 0.5, 0.9), front=0.8)),
        Slot(_one("Dresser", (1.2, 0.5, 0.85))),
        Slot(_one("Shelf", (0.8, 0.35, 1.6)), p=0.5, required=False),
        Slot(_one("SideTable"), p=0.6, required=False),
        Slot(_one("Ottoman", front=0.6), where="middle", p=0.6, required=False),
        Slot(_one("HousePlant", front=0.4), p=0.5, required=False),
    ],
    "bedroom": [
        Slot(_bed),
        Slot(_desk),
        Slot(_one("Dresser", (1.2, 0.5, 0.85))),
        Slot(_one("Shelf", (0.9, 0.35, 1.6))),
        Slot(_one("LaundryHamper", front=0.6)),
        Slot(_one("Drawer", front=0.7), p=0.6, required=False),
        Slot(_one("GarbageCan", front=0.5), p=0.7, required=False),
        Slot(_one("ArmChair"), p=0.4, required=False),
        Slot(_one("HousePlant", front=0.4), p=0.5, required=False),
    ],
    "bathroom": [
        Slot(lambda rng: Group("bathtub", (Piece("Bathtub", size_m=(float(_choice(rng, (1.5, 1.6, 1.7))), 0.75,
                                                                        0.58)),), 0.7)),
        Slot(_one("Toilet", front=0.6)),
        Slot(_one("Sink", (0.9, 0.6, 0.92))),
        Slot(lambda rng: Group("counter top", (Piece("CounterTop", size_m=(float(_choice(rng, (0.7, 0.8, 1.0))), 0.6,
                                                                             0.92)),), 0.7)),
        Slot(_one("Drawer", front=0.7)),
        Slot(_one("Shelf", (0.8, 0.35, 1.6), front=0.6)),
        Slot(_one("TowelHolder", front=0.5)),
        Slot(_one("LaundryHamper", front=0.6)),
        Slot(_one("GarbageCan", front=0.5), p=0.8, required=False),
        Slot(_one("Cabinet", (0.6, 0.45, 0.8), front=0.7), p=0.4, required=False),
    ],
}


# ---- geometry ---------------------------------------------------------------------------------------------------


def _rotate(yaw_deg: int, x: float, y: float) -> tuple[float, float]:
    k = (yaw_deg // 90) % 4
    return ((x, y), (-y, x), (-x, -y), (y, -x))[k]


def _rot_rect(r: Rect, yaw_deg: int) -> Rect:
    xs, ys = zip(*(_rotate(yaw_deg, x, y) for x in (r.xmin, r.xmax) for y in (r.ymin, r.ymax)), strict=True)
    return Rect(min(xs), min(ys), max(xs), max(ys))


def _shift(r: Rect, dx: float, dy: float) -> Rect:
    return Rect(r.xmin + dx, r.ymin + dy, r.xmax + dx, r.ymax + dy)


def _hits(a: Rect, b: Rect) -> bool:
    return a.xmin < b.xmax - 1e-6 and b.xmin < a.xmax - 1e-6 and a.ymin < b.ymax - 1e-6 and b.ymin < a.ymax - 1e-6


def _within(r: Rect, room: Rect, margin: float) -> bool:
    return (r.xmin >= room.xmin + margin - 1e-6 and r.ymin >= room.ymin + margin - 1e-6
            and r.xmax <= room.xmax - margin + 1e-6 and r.ymax <= room.ymax - margin + 1e-6)


def _bbox(rects: list[Rect]) -> Rect:
    return Rect(min(r.xmin for r in rects), min(r.ymin for r in rects), max(r.xmax for r in rects),
                max(r.ymax for r in rects))


@dataclass
class _Placed:
    """A group turned by ``yaw`` (about the group origin): its pieces' centres and floor footprints, its zone."""

    group: Group
    yaw: int
    centres: list[tuple[float, float]]
    floor: list[Rect]
    zone: Rect


def _turn(group: Group, yaw: int, middle: bool) -> _Placed:
    local = [footprint(p.at, build(p.category, p.size_m).size_m, p.yaw_deg) for p in group.pieces if p.on is None]
    box, f = _bbox(local), group.front_m
    zone = (Rect(box.xmin - f, box.ymin - f, box.xmax + f, box.ymax + f) if middle
            else Rect(box.xmin, box.ymin - f, box.xmax, box.ymin))  # the group's front is -y in its own frame
    return _Placed(group, yaw, [_rotate(yaw, *p.at) for p in group.pieces], [_rot_rect(r, yaw) for r in local],
                   _rot_rect(zone, yaw))


@dataclass
class _Layout:
    room: Rect
    rng: np.random.Generator
    blocks: list[Rect] = field(default_factory=list)
    zones: list[Rect] = field(default_factory=list)
    items: list[tuple[_Placed, float, float]] = field(default_factory=list)  # (placed group, dx, dy)
    wall_of: dict[str, int] = field(default_factory=dict)  # slot name -> wall yaw
    unit_walls: list[int] = field(default_factory=list)
    direction: dict[int, int] = field(default_factory=dict)  # wall -> +1 / -1: where runs start

    def fits(self, pl: _Placed, dx: float, dy: float, zone_margin: float) -> bool:
        floor = [_shift(r, dx, dy) for r in pl.floor]
        zone = _shift(pl.zone, dx, dy)
        if not all(_within(r, self.room, WALL_GAP_M - 0.005) for r in floor):
            return False
        if not _within(zone, self.room, zone_margin):
            return False
        return not (any(_hits(r, b) for r in floor for b in self.blocks + self.zones)
                    or any(_hits(zone, b) for b in self.blocks))

    def add(self, pl: _Placed, dx: float, dy: float) -> None:
        self.blocks += [_shift(r, dx, dy) for r in pl.floor]
        self.zones.append(_shift(pl.zone, dx, dy))
        self.items.append((pl, dx, dy))

    def on_wall(self, group: Group, wall: int) -> bool:
        """First fit along ``wall`` from its run start (after a drawn lead gap), back against the wall."""
        pl = _turn(group, wall, middle=False)
        box = _bbox(pl.floor)
        r = self.room
        along_x = wall in (0, 180)
        length = (box.xmax - box.xmin) if along_x else (box.ymax - box.ymin)
        lo, hi = (r.xmin, r.xmax) if along_x else (r.ymin, r.ymax)
        n = int(np.floor((hi - lo - 2 * WALL_GAP_M - length) / STEP_M + 1e-9))
        if n < 0:
            return False
        steps = list(range(n + 1)) if self.direction[wall] > 0 else list(range(n, -1, -1))
        lead = int(_choice(self.rng, (0, 0, 2, 5, 10)))
        steps = steps[lead:] + steps[:lead]
        for k in steps:
            s = lo + WALL_GAP_M + k * STEP_M
            if along_x:
                dx = s - box.xmin
                dy = (r.ymax - WALL_GAP_M - box.ymax) if wall == 0 else (r.ymin + WALL_GAP_M - box.ymin)
            else:
                dy = s - box.ymin
                dx = (r.xmin + WALL_GAP_M - box.xmin) if wall == 90 else (r.xmax - WALL_GAP_M - box.xmax)
            dx, dy = round(dx, 4), round(dy, 4)
            if self.fits(pl, dx, dy, 0.0):
                self.add(pl, dx, dy)
                return True
        return False

    def in_middle(self, group: Group, yaws) -> bool:
        """The free position nearest a drawn point near the room's centre, for the first yaw that has one."""
        r = self.room
        target = np.array([(r.xmin + r.xmax) / 2, (r.ymin + r.ymax) / 2]) + self.rng.uniform(-0.4, 0.4, 2)
        xs = np.arange(r.xmin, r.xmax + 1e-9, 2 * STEP_M)
        ys = np.arange(r.ymin, r.ymax + 1e-9, 2 * STEP_M)
        pts = np.array([(x, y) for x in xs for y in ys])
        pts = pts[np.lexsort((pts[:, 1], pts[:, 0], np.round(np.hypot(*(pts - target).T), 6)))]
        for yaw in yaws:
            pl = _turn(group, yaw, middle=True)
            for x, y in pts:
                if self.fits(pl, round(float(x), 4), round(float(y), 4), WALL_GAP_M):
                    self.add(pl, round(float(x), 4), round(float(y), 4))
                    return True
        return False


def _place_slot(lay: _Layout, slot: Slot, group: Group) -> bool:
    where = slot.where if slot.where != "either" else _choice(lay.rng, ("wall", "middle"))
    faced = lay.wall_of.get(slot.face) if slot.face else None
    if where == "middle":
        yaws = [(faced + 180) % 360] if faced is not None else list(lay.rng.permutation(_WALLS))
        return lay.in_middle(group, [int(y) for y in yaws])
    walls = [int(w) for w in lay.rng.permutation(_WALLS)]
    if faced is not None:
        walls = [(faced + 180) % 360]
    elif slot.unit and lay.rng.random() < 0.8:  # mostly continue a run of units, sometimes start another
        walls = [w for w in walls if w in lay.unit_walls] + [w for w in walls if w not in lay.unit_walls]
    for wall in walls:
        if lay.on_wall(group, wall):
            if slot.name:
                lay.wall_of[slot.name] = wall
            if slot.unit and wall not in lay.unit_walls:
                lay.unit_walls.append(wall)
            return True
    return False


def _layout(category: str, room: Rect, rng, keep_out: list[Rect] = ()) -> _Layout | None:
    """``keep_out``: floor no furniture may take (in front of a house's doors)."""
    lay = _Layout(room, rng, direction={w: int(_choice(rng, (-1, 1))) for w in _WALLS})
    lay.zones += list(keep_out)
    slots = list(SLOTS[category])
    units = [i for i, s in enumerate(slots) if s.unit and s.required]  # the run's units in a drawn order
    for i, j in zip(units, rng.permutation(units), strict=True):
        slots[i] = SLOTS[category][int(j)]
    for slot in slots:
        if rng.random() >= slot.p:
            continue
        if not _place_slot(lay, slot, slot.make(rng)) and slot.required:
            return None
    return lay


def _walkable(room: Rect, blocks: list[Rect]) -> OccupancyGrid | None:
    """The grid ``build_scene`` will use, when its free points form one connected region."""
    grid = OccupancyGrid.from_footprints([room], blocks, agent_radius_m=AGENT_RADIUS_M)
    cells = grid.free_cells()
    if len(cells) < 0.25 * grid.free.size or len(grid.reachable(cells[0])) != len(cells):
        return None
    return grid


# ---- the scene mapping ------------------------------------------------------------------------------------------


def _r(v: float) -> float:
    return round(float(v), 3)


def _furniture(lay: _Layout) -> tuple[list[dict], list[str]]:
    """Furniture entries with ids like the hand-written scenes (``countertop_2``), and a sentence per wall."""
    counts: Counter = Counter()
    out, where = [], {}
    for pl, dx, dy in lay.items:
        ids = []
        for p, (cx, cy) in zip(pl.group.pieces, pl.centres, strict=True):
            stem = _ID_STEM.get(p.category, p.category.lower())
            counts[stem] += 1
            ids.append(f"{stem}_{counts[stem]}")
            item = {"id": ids[-1], "category": p.category, "pos": [_r(cx + dx), _r(cy + dy)],
                    "yaw_deg": (pl.yaw + p.yaw_deg) % 360}
            if p.size_m is not None:
                item["size_m"] = [_r(v) for v in p.size_m]
            if p.on is not None:
                item["on"] = ids[p.on]
            out.append(item)
        side = _side(lay.room, _bbox([_shift(r, dx, dy) for r in pl.floor]))
        where.setdefault(side, []).append(pl.group.label)
    text = [f"{side}: {', '.join(labels)}" for side, labels in sorted(where.items())]
    return out, text


def _side(room: Rect, box: Rect) -> str:
    gaps = {"north wall": room.ymax - box.ymax, "south wall": box.ymin - room.ymin,
            "west wall": box.xmin - room.xmin, "east wall": room.xmax - box.xmax}
    side, gap = min(gaps.items(), key=lambda kv: kv[1])
    return side if gap < WALL_GAP_M + 0.01 else "middle"


@dataclass
class _Receptacle:
    """A receptacle's surfaces in world coordinates, and what already takes room on each."""

    id: str
    category: str
    yaw: int
    surfaces: list[tuple[str, str, np.ndarray, tuple[float, float], float]]  # name, kind, centre, half, clearance
    taken: dict[str, list[Rect]] = field(default_factory=dict)
    count: int = 0


def _receptacle(oid: str, category: str, pos, yaw: int, size=None) -> _Receptacle:
    model = build(category, size)
    a = np.radians(yaw)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    surfs = []
    for link, s in model.surfaces():
        local = np.array(link.pos[:2]) + np.array(s.center[:2])
        surfs.append((s.name, s.kind, np.asarray(pos[:2], float) + rot @ local, half_extents(*s.half_extent_m, yaw),
                      s.clearance_m))
    return _Receptacle(oid, category, yaw, surfs)


def _spot(rec: _Receptacle, category: str, rng):
    """(entry fields, footprint, surface name, world xy) of a free spot for a ``category`` on ``rec``, on a surface
    that clears its height, found as ``build_scene`` will find it; None when there is none."""
    key = "on" if CATEGORIES[rec.category].receptacle == "on" else "in"
    refs = [s for s in rec.surfaces if (s[1] == "on") == (key == "on")]
    size = build(category).size_m
    ok = [s for s in refs if s[1] == "basin" or size[2] <= s[4] + 1e-6]  # shelves above and lids must clear it
    obj_half = half_extents(size[0] / 2, size[1] / 2, rec.yaw)
    for k in rng.permutation(len(ok)):
        name, _, c, half, _ = ok[int(k)]
        at = None
        if min(half) > 0.12:  # spread things over big surfaces: prefer a drawn point, not the centre
            room = [max(0.0, half_extents(*half, rec.yaw)[i] - size[i] / 2) for i in (0, 1)]
            at = [round(float(rng.uniform(-room[i], room[i])) / STEP_M) * STEP_M for i in (0, 1)]
            at = [_r(v) for v in at]
        prefer = c if at is None else c + np.array(_rotate(rec.yaw, *at))
        xy = _free_spot(c, half, obj_half, rec.taken.get(name, []), prefer)
        if xy is None:
            continue
        entry = {key: rec.id}
        if len(refs) > 1:
            entry["surface"] = name
        if at is not None:
            entry["at"] = at
        fp = Rect(xy[0] - obj_half[0], xy[1] - obj_half[1], xy[0] + obj_half[0], xy[1] + obj_half[1])
        return entry, fp, name, xy
    return None


def _objects(category: str, furniture: list[dict], rng) -> list[dict] | None:
    """Carried objects spread over the receptacles (fewest objects first), then one inside a small receptacle."""
    recs: dict[str, _Receptacle] = {}
    for f in furniture:
        info = CATEGORIES[f["category"]]
        if info.role == "carrier" and f["category"] not in NO_START:
            recs[f["id"]] = _receptacle(f["id"], f["category"], f["pos"], f["yaw_deg"], f.get("size_m"))
    for f in furniture:  # appliances and the TV take room on the top they stand on
        if "on" in f:
            base = recs.get(f["on"])
            name = next(s[0] for s in base.surfaces if s[1] == "on")
            base.taken.setdefault(name, []).append(footprint(f["pos"], build(f["category"], f.get("size_m")).size_m,
                                                             f["yaw_deg"]))
    pool = CARRIED_POOL[category].split()
    n = int(rng.integers(MIN_OBJECTS + 1, MIN_OBJECTS + 5))
    order = [pool[i] for i in rng.permutation(len(pool))]
    order += [pool[int(i)] for i in rng.integers(len(pool), size=2 * n)]  # repeats, when the pool runs out
    counts: Counter = Counter()
    objects, nested = [], []
    for cat in order:
        if len(objects) >= n - 1:
            break
        if counts[cat] >= 2:
            continue
        cands = [r for r in recs.values() if can_place(cat, r.category)]
        rng.shuffle(cands)
        for rec in sorted(cands, key=lambda r: r.count):
            got = _spot(rec, cat, rng)
            if got is None:
                continue
            counts[cat] += 1
            oid = f"{cat.lower()}_{counts[cat]}"
            objects.append(_take(rec, got, oid, cat))
            if CATEGORIES[cat].receptacle is not None:
                nested.append(_receptacle(oid, cat, got[3], rec.yaw))
            break
    for rec in [nested[int(i)] for i in rng.permutation(len(nested))]:  # one object inside a small receptacle
        inner = [c for c in pool if can_place(c, rec.category) and counts[c] < 2]
        for cat in [inner[int(i)] for i in rng.permutation(len(inner))]:
            got = _spot(rec, cat, rng)
            if got is not None:
                counts[cat] += 1
                objects.append(_take(rec, got, f"{cat.lower()}_{counts[cat]}", cat))
                return objects
    return objects if len(objects) >= MIN_OBJECTS else None


def _take(rec: _Receptacle, got, oid: str, category: str) -> dict:
    entry, fp, surface, _ = got
    rec.taken.setdefault(surface, []).append(fp)
    rec.count += 1
    return {"id": oid, "category": category, **entry}


def _spawns(grid: OccupancyGrid, furniture: list[dict], rng) -> tuple[list, list]:
    free = set(grid.free_cells())
    open_ = sorted(c for c in free if all((c[0] + di, c[1] + dj) in free for di, dj in ((1, 0), (0, 1), (-1, 0),
                                                                                           (0, -1))))
    open_ = open_ or sorted(free)
    ego = open_[int(rng.integers(len(open_)))]
    far = [c for c in open_ if abs(c[0] - ego[0]) + abs(c[1] - ego[1]) >= 6] or [c for c in open_ if c != ego]
    human = far[int(rng.integers(len(far)))]
    pts = np.array([f["pos"] for f in furniture])
    return ([*map(_r, grid.center(*ego)), _busy_heading(grid.center(*ego), pts)],
            [*map(_r, grid.center(*human)), _busy_heading(grid.center(*human), pts)])


def _busy_heading(xy, pts: np.ndarray) -> int:
    """The heading (0 = +x, counter-clockwise) whose 90-degree view holds the most furniture: a spawn faces things."""
    d = pts - np.asarray(xy)
    ang = np.degrees(np.arctan2(d[:, 1], d[:, 0]))
    counts = {h: int(np.sum(np.abs((ang - h + 180) % 360 - 180) < 45)) for h in _WALLS}
    return max(sorted(counts), key=lambda h: counts[h])


def _draw(category: str, seed: int, name: str, rng, size=None) -> dict | None:
    widths, (d0, d1) = ROOM_SIZE_M[category]
    w = float(_choice(rng, widths))
    h = float(_choice(rng, np.arange(d0, d1 + 1e-9, 0.25)))
    if size is not None:  # drawn all the same, so the rest of the stream is as without a size
        w, h = map(float, size)
    room = Rect(0.0, 0.0, w, h)
    lay = _layout(category, room, rng)
    grid = _walkable(room, lay.blocks) if lay is not None else None
    if grid is None:
        return None
    furniture, text = _furniture(lay)
    if sum(CATEGORIES[f["category"]].role == "carrier" for f in furniture) < MIN_CARRIERS:
        return None
    objects = _objects(category, furniture, rng)
    if objects is None:
        return None
    ego, human = _spawns(grid, furniture, rng)
    n_lights = 1 if w < 4 else 2 if w < 6 else 3
    lights = [{"pos": [_r(w * (k + 0.5) / n_lights), _r(h / 2), 2.3]} for k in range(n_lights)]
    label = category.replace("_", " ")
    flag = f" --size {w:g},{h:g}" if size is not None else ""
    desc = (f"Generated {label}, {w:g} x {h:g} m (hitmem scenes generate {category} --seed {seed}{flag}). "
            + "; ".join(text) + ".")
    return {"name": name, "category": category, "description": desc,
            "rooms": [{"name": category, "type": category, "min": [0.0, 0.0], "max": [w, h]}],
            "furniture": furniture, "objects": objects, "lights": lights, "ego_spawn": ego, "human_spawn": human}


def generate_scene(category: str, seed: int, *, name: str | None = None, size=None) -> dict:
    """A scene mapping (as a scene YAML holds it) for a room ``category``, a pure function of (category, seed,
    size); ``name`` defaults to ``gen_<category>_<seed>``; ``size`` (width, depth) in metres, multiples of 0.25
    from 2.5 to 8, replaces the category's drawn size. Bad arguments raise SceneError (one line)."""
    if category not in ROOM_TYPES:
        raise SceneError(f"scenes generate: category: unknown room category '{category}'."
                         f"{suggest(category, ROOM_TYPES)} One of: {', '.join(ROOM_TYPES)}")
    check_seed(seed, "scenes generate")
    if size is not None:
        size = tuple(size)
        if len(size) != 2 or not all(isinstance(v, (int, float)) and 2.5 <= v <= 8.0 and abs(4 * v - round(4 * v))
                                     < 1e-9 for v in size):
            raise SceneError(f"scenes generate: --size: width,depth in metres, multiples of 0.25 from 2.5 to 8, got "
                             f"{','.join(map(str, size))}")
    name = name or f"gen_{category}_{seed}"
    rng = np.random.default_rng([zlib.crc32(category.encode()), int(seed)])
    return first_valid(lambda: _draw(category, int(seed), name, rng, size), name, f"{category} layout for seed {seed}")


def check_seed(seed, where: str) -> None:
    """A generator's seed: a non-negative integer (SceneError, one line, otherwise)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise SceneError(f"{where}: --seed: must be a non-negative integer, got {seed!r}")


def settles(scene) -> bool:
    """Whether every carried object still rests where the scene puts it once physics has settled the world, upright
    (tilted under 20 degrees): a spatula stood in a pot can tip out onto the stove under it (house_8r_1's first
    draw did)."""
    from .world import World

    world = World(scene)
    return all(world.support_of(o) == (p, scene.parent_surface[o]) and world._tilt_deg(o) < 20.0
               for o, p in scene.parents.items())


def first_valid(draw: Callable[[], dict | None], name: str, what: str) -> dict:
    """The first of up to MAX_DRAWS draws (``draw()``: a scene mapping or None) that ``build_scene`` accepts (the
    geometry and reachability checks ``hitmem validate`` runs) and that :func:`settles`."""
    for _ in range(MAX_DRAWS):
        data = draw()
        if data is None:
            continue
        try:
            scene = build_scene(parse_scene(data, f"<generated {name}>"))
        except SceneError:
            continue
        if not settles(scene):
            continue
        return data
    raise RuntimeError(f"no valid {what} in {MAX_DRAWS} draws")  # a generator bug


# ---- writing ------------------------------------------------------------------------------------------------------


def _value(v) -> str:
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _flow(d: dict) -> str:
    return "{" + ", ".join(f"{k}: {_value(v)}" for k, v in d.items()) + "}"


def scene_yaml(data: dict) -> str:
    """The mapping as a scene file in the hand-written files' style: one flow mapping per item (``doors``, a
    house's, after the rooms)."""
    out = [f"name: {data['name']}", f"category: {data['category']}", f"description: {json.dumps(data['description'])}"]
    for key in ("rooms", "doors", "furniture", "objects", "lights"):
        if key == "doors" and key not in data:
            continue
        out.append(f"{key}:")
        out += [f"  - {_flow(item)}" for item in data[key]]
    out += [f"ego_spawn: {_value(data['ego_spawn'])}", f"human_spawn: {_value(data['human_spawn'])}"]
    return "\n".join(out) + "\n"


def write_scene(category: str, seed: int, out: Path, size=None) -> Path:
    """``hitmem scenes generate``: the scene named after the file, written to ``out`` (a .yaml path)."""
    return write_generated(out, lambda name: generate_scene(category, seed, name=name, size=size))


def write_generated(out: Path, make: Callable[[str], dict]) -> Path:
    """``make(name)``'s scene, named after the file, written to ``out`` (a .yaml path) as :func:`scene_yaml`."""
    out = Path(out)
    if out.suffix not in (".yaml", ".yml"):
        raise SceneError(f"--out: '{out}' must be a .yaml file")
    from ..outputs import write_atomic

    return write_atomic(out, scene_yaml(make(out.stem)))


__all__ = ["generate_scene", "scene_yaml", "write_scene", "ROOM_SIZE_M", "SLOTS"]
