"""Scene files: the YAML schema, loading, and the one-line errors a user sees for bad input.

A scene YAML is data: rooms as axis-aligned boxes (walls run along their edges), door openings, furniture with a
pose and size, objects placed on or in named furniture (or in another object, e.g. an apple in a bowl), lights,
and spawn poses. Frames: world x east, y north, z up, metres; headings in degrees counter-clockwise from +x;
furniture ``yaw_deg`` 0 means its front faces -y (south). See README "Adding a scene".

Errors: every problem becomes a :class:`SceneError` whose text is one line, ``<file>: <field>: <problem>``.
This module checks the file on its own (schema, names, categories); ``scene.py`` checks the geometry.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from ..environment import SCENE_PATH_ENV, scene_path
from ..vocabulary import CATEGORIES, can_place, category, suggest
from ..yamlio import OneLineError, read_yaml, validate_model

SCENE_ROOT = Path(__file__).resolve().parents[2] / "scenes"
SCENE_CATEGORIES = ("kitchen", "living_room", "bedroom", "bathroom", "house")
ROOM_TYPES = ("kitchen", "living_room", "bedroom", "bathroom")
_ID = re.compile(r"^[a-z][a-z0-9_]*$")
MAX_COORD_M = 100.0  # plan coordinates stay within this many metres of the origin (the grid covers the rooms)
SIZE_RANGE_M = (0.05, 10.0)  # furniture sizes: the builders lay out parts per ~0.5 m, so keep them bounded


class SceneError(OneLineError):
    """A bad scene file or name; ``str(err)`` is one line naming the file and the field."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True, allow_inf_nan=False)


Coord = Annotated[float, Field(ge=-MAX_COORD_M, le=MAX_COORD_M)]
Vec2 = tuple[Coord, Coord]
Vec3 = tuple[float, float, float]
Rgba = tuple[float, float, float, float]


class RoomSpec(_Strict):
    name: str
    type: Literal["kitchen", "living_room", "bedroom", "bathroom", "corridor"]  # a corridor: a house's hallway
    min: Vec2
    max: Vec2
    floor_rgba: Rgba | None = None
    wall_rgba: Rgba | None = None


class DoorSpec(_Strict):
    at: Vec2 = Field(description="a point on a wall line: the centre of the opening")
    width_m: float = Field(1.0, gt=0.5, le=3.0)


class FurnitureSpec(_Strict):
    id: str
    category: str
    pos: Vec2 = Field(description="footprint centre, world metres")
    yaw_deg: Literal[0, 90, 180, 270] = 0
    size_m: Vec3 | None = None
    on: str | None = Field(None, description="stands on top of this furniture item (Microwave, CoffeeMachine)")
    asset: str | None = Field(None, description="a user's MJCF file (relative to the scene file) instead of the "
                                                "category's built-in model; README 'Bring your own assets'")
    surfaces: list[str] | None = Field(None, description="with asset: the box sites that are receptacle surfaces "
                                                         "(default: every site named surface_*)")
    joints: dict[str, float] | None = Field(None, description="with asset: the openable joints and their open "
                                                              "values (default: every named hinge or slide joint, "
                                                              "open at its range's far end)")

    @field_validator("size_m")
    @classmethod
    def _bounded(cls, v):
        lo, hi = SIZE_RANGE_M
        if v is not None and not all(lo <= x <= hi for x in v):
            raise ValueError(f"sizes must be between {lo} and {hi} m")
        return v


class ObjectSpec(_Strict):
    id: str
    category: str
    on: str | None = None
    in_: str | None = Field(None, alias="in")
    at: Vec2 | None = Field(None, description="preferred offset from the surface centre (receptacle frame)")
    surface: str | None = None
    yaw_deg: float = 0.0

    @property
    def receptacle(self) -> str:
        return self.on or self.in_ or ""


class LightSpec(_Strict):
    pos: Vec3
    diffuse: Vec3 = (0.45, 0.45, 0.45)


class SceneSpec(_Strict):
    name: str
    category: Literal["kitchen", "living_room", "bedroom", "bathroom", "house"]
    description: str = ""
    wall_height_m: float = Field(2.5, gt=1.8, le=4.0)
    rooms: list[RoomSpec] = Field(min_length=1)
    doors: list[DoorSpec] = []
    furniture: list[FurnitureSpec] = []
    objects: list[ObjectSpec] = []
    lights: list[LightSpec] = []
    ego_spawn: Vec3 = Field(description="x, y, heading_deg of the ego robot")
    human_spawn: Vec3 = Field(description="x, y, heading_deg of the external agent")
    source: str = Field("", exclude=True)

    @property
    def room_count(self) -> int:
        """Rooms, a house's corridor not counted (the scalability study's x axis)."""
        return sum(r.type != "corridor" for r in self.rooms)

    def item(self, ident: str) -> FurnitureSpec | ObjectSpec | None:
        for it in (*self.furniture, *self.objects):
            if it.id == ident:
                return it
        return None


def parse_scene(data, source: str = "<scene>") -> SceneSpec:
    """Validate a parsed YAML mapping; raise SceneError with one line on the first problem."""
    spec = validate_model(SceneSpec, data, source, SceneError, "scene")
    _check_names(spec)
    return spec


def _fail(spec: SceneSpec, field: str, msg: str):
    raise SceneError(f"{spec.source}: {field}: {msg}")


def _check_names(spec: SceneSpec) -> None:
    seen: set[str] = set()
    rooms = [r.name for r in spec.rooms]
    if len(set(rooms)) != len(rooms):
        _fail(spec, "rooms", "room names must be unique")
    for i, r in enumerate(spec.rooms):
        if not (r.min[0] < r.max[0] and r.min[1] < r.max[1]):
            _fail(spec, f"rooms[{i}]", f"min {r.min} must be below max {r.max}")
    for kind, items in (("furniture", spec.furniture), ("objects", spec.objects)):
        for i, it in enumerate(items):
            field = f"{kind}[{i}]"
            if not _ID.fullmatch(it.id):
                _fail(spec, f"{field}.id", f"'{it.id}' must be lower_snake_case")
            if it.id in seen:
                _fail(spec, f"{field}.id", f"duplicate id '{it.id}'")
            seen.add(it.id)
            try:
                info = category(it.category)
            except KeyError as e:
                _fail(spec, f"{field}.category", e.args[0])
            if kind == "furniture" and info.role not in ("carrier", "structure"):
                _fail(spec, f"{field}.category", f"'{it.category}' is a {info.role} object, list it under objects")
            if kind == "objects" and info.role != "carried":
                _fail(spec, f"{field}.category", f"'{it.category}' is not pickupable, list it under furniture")
    for i, f in enumerate(spec.furniture):
        if f.asset is None and (f.surfaces is not None or f.joints is not None):
            _fail(spec, f"furniture[{i}].{'surfaces' if f.surfaces is not None else 'joints'}",
                  "only for a user asset (give 'asset: FILE.xml')")
        if f.asset is not None and f.size_m is not None:
            _fail(spec, f"furniture[{i}].size_m", "a user asset's size is its model's; remove size_m")
        if f.on is not None and not any(g.id == f.on for g in spec.furniture):
            _fail(spec, f"furniture[{i}].on", f"no furniture '{f.on}'.{suggest(f.on, [g.id for g in spec.furniture])}")
    for i, o in enumerate(spec.objects):
        field = f"objects[{i}]"
        if (o.on is None) == (o.in_ is None):
            _fail(spec, field, "give exactly one of 'on' or 'in'")
        key = "on" if o.on else "in"
        if spec.item(o.receptacle) is None:
            _fail(spec, f"{field}.{key}", f"no furniture or object '{o.receptacle}'."
                  f"{suggest(o.receptacle, [x.id for x in (*spec.furniture, *spec.objects)])}")
        rec = CATEGORIES[spec.item(o.receptacle).category]
        if rec.receptacle is None:
            _fail(spec, f"{field}.{key}", f"'{o.receptacle}' ({rec.name}) is not a receptacle")
        if key == "on" and rec.receptacle != "on":
            _fail(spec, f"{field}.on", f"'{o.receptacle}' ({rec.name}) holds objects inside: use 'in'")
        if key == "in" and rec.receptacle == "on":
            _fail(spec, f"{field}.in", f"'{o.receptacle}' ({rec.name}) holds objects on top: use 'on'")
        if not can_place(o.category, rec.name):
            _fail(spec, f"{field}.{key}", f"{o.category} cannot be placed {key} {rec.name}")


def load_scene_file(path: str | Path) -> SceneSpec:
    """Read and validate one scene YAML (schema and names; geometry is checked when it is built)."""
    path = Path(path)
    spec = parse_scene(read_yaml(path, SceneError), str(path))
    if spec.name != path.stem:
        _fail(spec, "name", f"'{spec.name}' must equal the file name '{path.stem}'")
    return spec


def scene_files(root: Path | None = None) -> dict[str, Path]:
    """All scene files by scene name: under ``root`` (its category folders), or, by default, the shipped
    ``scenes/`` and then each folder of :func:`scene_path` (its YAML files and those of its subfolders). A user's
    scene that has a shipped scene's name, or two users' scenes of one name, is an error naming both files."""
    if root is not None:
        return {p.stem: p for p in sorted(root.glob("*/*.yaml"))}
    files = scene_files(SCENE_ROOT)
    for folder in scene_path():
        for p in sorted([*folder.glob("*.yaml"), *folder.glob("*/*.yaml")]):
            if p.stem in files and files[p.stem] != p:
                raise SceneError(f"{p}: scene '{p.stem}' is also {files[p.stem]}; rename one ({SCENE_PATH_ENV})")
            files[p.stem] = p
    return files


def resolve_scene(name_or_path: str, root: Path | None = None) -> Path:
    """A scene name (``kitchen_1``) or a path to a YAML -> its path; unknown names raise SceneError."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml"):
        if not p.exists():
            raise SceneError(f"{p}: no such scene file")
        return p
    files = scene_files(root)
    if name_or_path not in files:
        raise SceneError(f"scene: unknown scene '{name_or_path}'.{suggest(name_or_path, files)}"
                         f" Known: {', '.join(files) or 'none'}")
    return files[name_or_path]
