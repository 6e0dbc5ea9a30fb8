"""The object vocabulary: every category the toolkit knows, with its role and receptacle rules.

This is ground truth about *kinds* of things (what a Fridge is, what may be put in it); it says nothing about a
particular scene. Roles follow DESIGN.md: ``carrier`` (furniture and appliances that hold objects), ``carried``
(pickupable objects, some of which are small receptacles themselves, e.g. Bowl, Plate, Box), ``structure``
(walls, floors, decoration that holds nothing) and ``agent`` (the ego robot and the human).

Placement compatibility is written in the spirit of AI2-THOR's PlacementRestrictions (REFERENCE.md section 3) for
this vocabulary: ``PLACEMENT[carried] -> receptacle categories``. Sizes are outer extents in metres
(x = width, y = depth, z = height) in the asset's own frame; scenes may override furniture sizes.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

ON, IN, BASIN = "on", "in", "basin"


@dataclass(frozen=True)
class CategoryInfo:
    """Static facts about one category.

    receptacle: ``on`` (objects rest on top), ``in`` (inside a compartment), ``basin`` (in a hollow), or None.
    size_m: default outer extents (x, y, z) in metres.
    """

    name: str
    role: str
    size_m: tuple[float, float, float]
    receptacle: str | None = None
    pickupable: bool = False
    openable: bool = False
    label: str = ""  # natural-language label ("salt shaker"); defaults from the CamelCase name

    @property
    def text(self) -> str:
        return self.label or _split_camel(self.name)


def _split_camel(name: str) -> str:
    out = []
    for i, ch in enumerate(name):
        if ch.isupper() and i and not name[i - 1].isupper():
            out.append(" ")
        out.append(ch.lower())
    return "".join(out)


def _c(name, role, size, receptacle=None, pickupable=False, openable=False, label=""):
    return CategoryInfo(name, role, tuple(float(v) for v in size), receptacle, pickupable, openable, label)


_CARRIERS = [
    _c("CounterTop", "carrier", (1.8, 0.65, 0.92), ON),
    _c("DiningTable", "carrier", (1.4, 0.9, 0.76), ON),
    _c("Fridge", "carrier", (0.75, 0.72, 1.8), IN, openable=True, label="refrigerator"),
    _c("Cabinet", "carrier", (0.8, 0.5, 0.9), IN, openable=True),
    _c("Drawer", "carrier", (0.5, 0.45, 0.6), IN, openable=True),
    _c("Microwave", "carrier", (0.5, 0.38, 0.3), IN, openable=True),
    _c("Sink", "carrier", (0.9, 0.6, 0.92), BASIN),
    _c("StoveBurner", "carrier", (0.76, 0.65, 0.92), ON, label="stove burner"),
    _c("Shelf", "carrier", (0.9, 0.35, 1.6), ON),
    _c("CoffeeTable", "carrier", (1.1, 0.6, 0.45), ON),
    _c("SideTable", "carrier", (0.5, 0.5, 0.6), ON),
    _c("TVStand", "carrier", (1.4, 0.45, 0.55), ON, label="tv stand"),
    _c("Sofa", "carrier", (2.0, 0.9, 0.85), ON),
    _c("ArmChair", "carrier", (0.9, 0.85, 0.9), ON, label="armchair"),
    _c("Ottoman", "carrier", (0.6, 0.6, 0.42), ON),
    _c("Dresser", "carrier", (1.2, 0.5, 0.85), ON),
    _c("Desk", "carrier", (1.3, 0.65, 0.75), ON),
    _c("Bed", "carrier", (1.6, 2.05, 0.55), ON),
    _c("Toilet", "carrier", (0.4, 0.7, 0.78), ON),
    _c("Bathtub", "carrier", (1.6, 0.75, 0.58), BASIN),
    _c("TowelHolder", "carrier", (0.6, 0.12, 1.2), ON, label="towel holder"),
    _c("GarbageCan", "carrier", (0.32, 0.32, 0.45), BASIN, label="garbage can"),
    _c("LaundryHamper", "carrier", (0.45, 0.4, 0.62), IN, openable=True, label="laundry hamper"),
    _c("Chair", "carrier", (0.45, 0.5, 0.9), ON),
    _c("CoffeeMachine", "carrier", (0.3, 0.32, 0.4), ON, label="coffee machine"),
]

_STRUCTURE = [
    _c("Television", "structure", (1.1, 0.08, 0.65)),
    _c("FloorLamp", "structure", (0.4, 0.4, 1.6), label="floor lamp"),
    _c("HousePlant", "structure", (0.4, 0.4, 0.9), label="house plant"),
    _c("Painting", "structure", (0.8, 0.04, 0.6)),  # the panel; it hangs on a wall (furniture.WALL_HUNG)
    _c("Mirror", "structure", (0.6, 0.03, 0.8)),
    _c("Wall", "structure", (1.0, 0.1, 2.5)),
    _c("Floor", "structure", (1.0, 1.0, 0.02)),
    _c("Ceiling", "structure", (1.0, 1.0, 0.02)),
]

_CARRIED = [
    # kitchen
    _c("Apple", "carried", (0.08, 0.08, 0.085), pickupable=True),
    _c("Bread", "carried", (0.26, 0.12, 0.12), pickupable=True),
    _c("Egg", "carried", (0.045, 0.045, 0.06), pickupable=True),
    _c("Tomato", "carried", (0.075, 0.075, 0.065), pickupable=True),
    _c("Potato", "carried", (0.1, 0.065, 0.06), pickupable=True),
    _c("Lettuce", "carried", (0.17, 0.17, 0.15), pickupable=True),
    _c("Bowl", "carried", (0.17, 0.17, 0.07), BASIN, pickupable=True),
    _c("Cup", "carried", (0.08, 0.08, 0.11), BASIN, pickupable=True),
    _c("Mug", "carried", (0.12, 0.085, 0.1), BASIN, pickupable=True),
    _c("Plate", "carried", (0.26, 0.26, 0.025), ON, pickupable=True),
    _c("Pot", "carried", (0.3, 0.22, 0.16), BASIN, pickupable=True),
    _c("Pan", "carried", (0.45, 0.26, 0.06), BASIN, pickupable=True),
    _c("Kettle", "carried", (0.22, 0.16, 0.22), pickupable=True),
    _c("Knife", "carried", (0.3, 0.03, 0.02), pickupable=True),
    _c("ButterKnife", "carried", (0.21, 0.02, 0.012), pickupable=True, label="butter knife"),
    _c("Fork", "carried", (0.19, 0.025, 0.012), pickupable=True),
    _c("Spoon", "carried", (0.18, 0.035, 0.015), pickupable=True),
    _c("Spatula", "carried", (0.3, 0.07, 0.02), pickupable=True),
    _c("SaltShaker", "carried", (0.045, 0.045, 0.1), pickupable=True, label="salt shaker"),
    _c("PepperShaker", "carried", (0.045, 0.045, 0.1), pickupable=True, label="pepper shaker"),
    _c("DishSponge", "carried", (0.1, 0.07, 0.035), pickupable=True, label="dish sponge"),
    # living room
    _c("Box", "carried", (0.35, 0.28, 0.22), IN, pickupable=True, openable=True),
    _c("RemoteControl", "carried", (0.17, 0.05, 0.022), pickupable=True, label="remote control"),
    _c("Laptop", "carried", (0.34, 0.24, 0.22), pickupable=True),
    _c("Pillow", "carried", (0.45, 0.45, 0.14), pickupable=True),
    _c("KeyChain", "carried", (0.08, 0.03, 0.012), pickupable=True, label="key chain"),
    _c("CreditCard", "carried", (0.086, 0.054, 0.003), pickupable=True, label="credit card"),
    _c("Vase", "carried", (0.13, 0.13, 0.26), pickupable=True),
    _c("Watch", "carried", (0.045, 0.22, 0.012), pickupable=True),
    _c("Newspaper", "carried", (0.3, 0.22, 0.015), pickupable=True),
    _c("Statue", "carried", (0.1, 0.1, 0.22), pickupable=True),
    # bedroom
    _c("Book", "carried", (0.16, 0.23, 0.035), pickupable=True),
    _c("AlarmClock", "carried", (0.13, 0.07, 0.1), pickupable=True, label="alarm clock"),
    _c("CellPhone", "carried", (0.075, 0.15, 0.009), pickupable=True, label="cell phone"),
    _c("Pen", "carried", (0.14, 0.012, 0.012), pickupable=True),
    _c("Pencil", "carried", (0.18, 0.008, 0.008), pickupable=True),
    _c("CD", "carried", (0.12, 0.12, 0.01), pickupable=True, label="cd"),
    _c("BasketBall", "carried", (0.24, 0.24, 0.24), pickupable=True, label="basketball"),
    _c("TeddyBear", "carried", (0.25, 0.2, 0.32), pickupable=True, label="teddy bear"),
    _c("BaseballBat", "carried", (0.84, 0.07, 0.07), pickupable=True, label="baseball bat"),
    # bathroom
    _c("ToiletPaper", "carried", (0.11, 0.11, 0.1), pickupable=True, label="toilet paper"),
    _c("SoapBar", "carried", (0.09, 0.06, 0.03), pickupable=True, label="soap bar"),
    _c("SoapBottle", "carried", (0.07, 0.07, 0.19), pickupable=True, label="soap bottle"),
    _c("Towel", "carried", (0.5, 0.06, 0.7), pickupable=True),
    _c("HandTowel", "carried", (0.3, 0.05, 0.4), pickupable=True, label="hand towel"),
    _c("SprayBottle", "carried", (0.09, 0.06, 0.25), pickupable=True, label="spray bottle"),
    _c("Candle", "carried", (0.07, 0.07, 0.12), pickupable=True),
    _c("Cloth", "carried", (0.25, 0.25, 0.02), pickupable=True),
    _c("TissueBox", "carried", (0.24, 0.12, 0.1), pickupable=True, label="tissue box"),
]

_AGENTS = [
    _c("Robot", "agent", (0.4, 0.4, 1.5), label="robot"),
    _c("Human", "agent", (0.5, 0.3, 1.7), label="human"),
]

CATEGORIES: dict[str, CategoryInfo] = {c.name: c for c in _CARRIERS + _STRUCTURE + _CARRIED + _AGENTS}
CARRIER_CATEGORIES = tuple(c.name for c in _CARRIERS)
CARRIED_CATEGORIES = tuple(c.name for c in _CARRIED)
FURNITURE_CATEGORIES = tuple(c.name for c in _CARRIERS + _STRUCTURE if c.name not in ("Wall", "Floor", "Ceiling"))

# Look-alike categories a realistic detector confuses (used by perception's noise model).
LOOKALIKES: dict[str, tuple[str, ...]] = {
    "Cup": ("Mug",), "Mug": ("Cup",),
    "SaltShaker": ("PepperShaker",), "PepperShaker": ("SaltShaker",),
    "Pen": ("Pencil",), "Pencil": ("Pen",),
    "Knife": ("ButterKnife",), "ButterKnife": ("Knife",),
    "Towel": ("HandTowel",), "HandTowel": ("Towel",),
    "SoapBottle": ("SprayBottle",), "SprayBottle": ("SoapBottle",),
    "Apple": ("Tomato",), "Tomato": ("Apple",),
    "Pot": ("Kettle",), "Kettle": ("Pot",),
    "Cloth": ("DishSponge",), "DishSponge": ("Cloth",),
    "SideTable": ("Dresser",), "Dresser": ("SideTable",),
}

# ----------------------------------------------------------------------------------------------------------------
# Placement compatibility: carried category -> receptacle categories that accept it.

_TABLES = {"CounterTop", "DiningTable", "CoffeeTable", "SideTable", "Desk", "Dresser", "TVStand", "Shelf"}
_SEATS = {"Sofa", "ArmChair", "Ottoman", "Chair", "Bed"}
_CLOSED_STORAGE = {"Cabinet", "Drawer"}


def _allow(cats: str, *groups: set[str] | str) -> dict[str, frozenset[str]]:
    allowed: set[str] = set()
    for g in groups:
        allowed |= {g} if isinstance(g, str) else set(g)
    return {c: frozenset(allowed) for c in cats.split()}


PLACEMENT: dict[str, frozenset[str]] = {
    **_allow("Apple Tomato Potato Egg", _TABLES - {"TVStand"}, "Fridge", "Microwave", "Sink", "Bowl", "Plate",
             "Pot", "Pan", "GarbageCan"),
    **_allow("Bread Lettuce", _TABLES - {"TVStand"}, "Fridge", "Microwave", "Sink", "Plate", "Pan", "Pot",
             "GarbageCan"),
    **_allow("Knife ButterKnife Fork Spoon Spatula", _TABLES - {"TVStand"}, _CLOSED_STORAGE, "Sink", "Bowl",
             "Plate", "Cup", "Mug", "Pot", "Pan"),
    **_allow("SaltShaker PepperShaker DishSponge", _TABLES - {"TVStand"}, _CLOSED_STORAGE, "Sink", "Plate"),
    **_allow("Bowl Plate", _TABLES, _CLOSED_STORAGE - {"Drawer"}, "Fridge", "Microwave", "Sink"),
    **_allow("Cup Mug", _TABLES, _CLOSED_STORAGE - {"Drawer"}, "Fridge", "Microwave", "Sink", "CoffeeMachine"),
    **_allow("Pot Pan Kettle", {"CounterTop", "DiningTable", "Shelf"}, "StoveBurner", "Sink", "Cabinet",
             "Fridge"),
    **_allow("RemoteControl KeyChain CreditCard Watch CellPhone Pen Pencil CD", _TABLES, _SEATS,
             _CLOSED_STORAGE, "Box"),
    **_allow("Book Newspaper Laptop", _TABLES, _SEATS, _CLOSED_STORAGE - {"Drawer"}),
    **_allow("AlarmClock Vase Statue Candle TissueBox", _TABLES),
    **_allow("Box", _TABLES, _SEATS - {"Chair"}),
    **_allow("Pillow", _SEATS),
    **_allow("BasketBall TeddyBear BaseballBat", _SEATS - {"Chair"}, {"Desk", "Dresser", "Shelf", "SideTable"}),
    **_allow("ToiletPaper SoapBar SoapBottle SprayBottle", {"CounterTop", "Shelf", "Dresser", "Toilet",
             "Bathtub"}, _CLOSED_STORAGE, "GarbageCan"),
    **_allow("Towel HandTowel", "TowelHolder", "LaundryHamper", "Bathtub"),
    **_allow("Cloth", {"CounterTop", "Shelf", "Dresser", "Toilet", "Bathtub", "Sink"}, _CLOSED_STORAGE,
             "LaundryHamper"),
}
PLACEMENT["SoapBar"] = PLACEMENT["SoapBar"] | {"Sink"}
PLACEMENT["Candle"] = PLACEMENT["Candle"] | {"Toilet", "Bathtub"}
PLACEMENT["TissueBox"] = PLACEMENT["TissueBox"] | {"Toilet"}


def can_place(obj_category: str, receptacle_category: str) -> bool:
    """True when AI2-THOR-like rules let ``obj_category`` rest on/in ``receptacle_category``."""
    return receptacle_category in PLACEMENT.get(obj_category, frozenset())


def suggest(name: str, choices) -> str:
    """' Did you mean: X?' for the closest choice, or '' when none is close."""
    match = difflib.get_close_matches(name, list(choices), n=1, cutoff=0.6)
    return f" Did you mean: {match[0]}?" if match else ""


def category(name: str) -> CategoryInfo:
    """Look a category up by name; unknown names raise KeyError with a did-you-mean hint."""
    try:
        return CATEGORIES[name]
    except KeyError:
        raise KeyError(f"unknown category '{name}'.{suggest(name, CATEGORIES)}") from None
