"""Draft the Dyna benchmark tasks (the HitMem paper's Dyna-THOR composition, re-created over our MuJoCo scenes).

What it writes:

* ``tasks/dyna/<scene>/<scene>_t1..t5.yaml`` for the 12 room scenes (60 long-term tasks), each pulling the shared
  fields (benchmark_version, scene, category) from ``tasks/dyna/<scene>/_common.yaml`` with ``include:``;
* ``tasks/smoke/smoke_<category>.yaml``: four short tasks (two sub-goals, one before_start displacement) for CI;
* ``tasks/houses_v1/house_<n>_t1..t2.yaml``: two tasks per multi-room house with an ``other_room`` displacement.

How: for every task slot a (displacement kind, trigger) pair is planned so that kinds (other_carrier,
near_original, closed_receptacle, moved_receptacle) and triggers (mostly before_start, about a third after_subgoal,
a few at_step) are mixed evenly over the benchmark. Candidates are drawn with a fixed-seed
``numpy.random.default_rng`` (one stream per scene, so ``--only SCENE`` redraws exactly that scene's tasks): a
sub-goal pattern (pick-and-place, two placements, open/put/close, take out of a closed receptacle, nest into a
movable receptacle and carry it, place then hold), target objects whose category is unique in the scene (or room),
receptacles named unambiguously, the human's ground-truth script for the displacement, and start poses near the
scene's spawns. Each candidate is acted out by ``compose_expert`` (ground truth), replayed with an instrumented copy
of ``replay_expert`` that checks every burst of the human was legal and did what its kind says (moved far, moved a
little, ended inside a closed receptacle, rode along in a moved receptacle, changed room), and rejected and redrawn
on any failure. A slot that finds no candidate in MAX_TRIES draws is retried with look-alike targets allowed (a
duplicated category named by where it starts, "the soap bar from the sink", never moved next to its twin), then
under another trigger, then as another kind; the run prints every such fallback. Accepted tasks are written,
loaded back with ``load_task_file``, checked against the scene and replayed with ``replay_expert``: success and
``steps == expert_steps`` are required.

The committed YAML files, not this script, are the benchmark: edits made by hand to a task file are authoritative,
and re-running the script overwrites them. Usage::

    .venv/bin/python tools/gen_dyna_tasks.py                 # everything
    .venv/bin/python tools/gen_dyna_tasks.py --only kitchen_2 # one unit: a room scene, house_N, smoke or smoke_<cat>
    .venv/bin/python tools/gen_dyna_tasks.py --jobs 2         # units in parallel (same files; ~3 min on 2 cores)
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
import zlib
from collections import Counter
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import numpy as np

from ..sim.actions import Action
from ..sim.env import DynaEnv
from ..vocabulary import CATEGORIES, can_place
from .episode import Episode
from .expert import LOOKS, ExpertError, compose_expert, replay_expert
from .protocol import scale_factor
from .spec import DYNA_HOUSES, DYNA_V2, HOUSES_V5, TASK_ROOT, TaskError, check_against_scene, load_task_file, parse_task

SEED = 20240917
TASKS = TASK_ROOT
ROOM_SCENES = [f"{c}_{i}" for c in ("kitchen", "living_room", "bedroom", "bathroom") for i in (1, 2, 3)]
HOUSES = ["house_2", "house_3", "house_4"]
SMOKE_SCENES = {"kitchen": "kitchen_1", "living_room": "living_room_1", "bedroom": "bedroom_1",
                "bathroom": "bathroom_1"}
SMOKE_KINDS = {"kitchen": "other_carrier", "living_room": "near_original", "bedroom": "closed_receptacle",
               "bathroom": "other_carrier"}
ROOM_STEPS = (15, 150)
HOUSE_STEPS = (30, 300)
SMOKE_STEPS = (8, 39)
MAX_TRIES = 120
V2_NEAR_M = 1.5  # v2's near_original: other furniture within this distance of the old place
VERBOSE = False

OC, NO, CR, MR, OR = "other_carrier", "near_original", "closed_receptacle", "moved_receptacle", "other_room"
BEFORE, AFTER, AT = "before_start", "after_subgoal", "at_step"
MOVABLE = ("Bowl", "Plate", "Pot", "Pan", "Box", "Cup", "Mug")
NEVER_DEST = ("GarbageCan",)  # the human tidies; it does not throw things away
SEATS = ("Sofa", "ArmChair", "Ottoman", "Chair", "Bed")
TABLES = ("DiningTable", "CoffeeTable", "Desk", "SideTable")

# kinds per scene (t1..t5 before shuffling): even over the 60 tasks. Bathrooms have no movable receptacle.
KIND_PLAN = {
    "kitchen_1": [MR, MR, OC, NO, CR], "kitchen_2": [MR, MR, OC, NO, CR], "kitchen_3": [MR, MR, OC, NO, CR],
    "living_room_1": [MR, MR, CR, NO, CR], "living_room_2": [MR, MR, OC, NO, CR],
    "living_room_3": [MR, MR, OC, NO, CR],
    "bedroom_1": [MR, OC, NO, CR, CR], "bedroom_2": [MR, OC, NO, CR, NO], "bedroom_3": [MR, OC, NO, CR, CR],
    # bathroom_3: nothing the ego could take out of its drawer is visible (see the report), and its hamper only
    # fits the hand towel already in it, so no closed_receptacle there
    "bathroom_1": [OC, NO, CR, OC, NO], "bathroom_2": [CR, OC, NO, CR, OC], "bathroom_3": [NO, OC, OC, NO, OC],
}
AT_STEP_SCENES = ("kitchen_2", "living_room_1", "living_room_3", "bedroom_2", "bathroom_3")

# ---- language ---------------------------------------------------------------------------------------------------

# medium / vague synonyms (clear wording keeps CategoryInfo.text)
SYNONYM = {"Fridge": "fridge", "CounterTop": "counter", "StoveBurner": "stove", "GarbageCan": "trash can",
           "LaundryHamper": "laundry basket", "TowelHolder": "towel rail", "CoffeeMachine": "coffee maker",
           "RemoteControl": "remote", "CellPhone": "phone", "ToiletPaper": "toilet roll", "TeddyBear": "teddy",
           "Sofa": "couch", "SprayBottle": "spray", "DishSponge": "sponge"}
PERSONAL = {"Book", "Laptop", "CellPhone", "Watch", "KeyChain", "CreditCard", "Pen", "Pencil", "TeddyBear",
            "BasketBall", "BaseballBat", "AlarmClock", "Mug", "Cup", "Towel", "Newspaper"}
# per category: 'some' (indefinite, indirect), 'the' (definite, contextual), 'use' (what it is for; optional)
HINTS = {
    "Apple": ("a piece of fruit", "the fruit I bought", "have a snack"),
    "Bread": ("something for sandwiches", "the loaf", "make a sandwich"),
    "Egg": ("something to fry for breakfast", "the egg for breakfast", "have breakfast"),
    "Tomato": ("something red for the salad", "the tomato for the salad", None),
    "Potato": ("something to roast for dinner", "the potato for dinner", None),
    "Lettuce": ("a head of salad", "the head of salad", None),
    "Bowl": ("something to eat cereal from", "the cereal bowl", "have some cereal"),
    "Cup": ("something to drink from", "my drinking cup", "have a drink"),
    "Mug": ("something for my coffee", "my coffee mug", "have my coffee"),
    "Plate": ("something to serve food on", "the dinner plate", "have dinner"),
    "Pot": ("something to cook soup in", "the soup pot", None),
    "Pan": ("something to fry things in", "the frying pan", None),
    "Kettle": ("something to boil water in", "the thing I boil water in", None),
    "Knife": ("something sharp to cut with", "the sharp knife", None),
    "ButterKnife": ("something to spread butter with", "the little knife for butter", None),
    "Fork": ("something to eat with", "the fork I eat with", "have dinner"),
    "Spoon": ("something to stir my tea with", "the spoon I stir my tea with", None),
    "Spatula": ("something to flip pancakes with", "the pancake flipper", None),
    "SaltShaker": ("something to salt the food with", "the salt", None),
    "PepperShaker": ("something to pepper the food with", "the pepper", None),
    "DishSponge": ("something to scrub the dishes with", "the thing I scrub dishes with", None),
    "Box": ("something to keep small things in", "the little storage box", None),
    "RemoteControl": ("something to change the channels with", "the thing for changing channels", "watch TV"),
    "Laptop": ("something to work on", "my computer", "get some work done"),
    "Pillow": ("something soft to lean on", "the cushion", "take a nap"),
    "KeyChain": ("something to keep my keys together", "my key ring", None),
    "CreditCard": ("something to pay with", "my card for paying", None),
    "Vase": ("something to put flowers in", "the flower vase", None),
    "Watch": ("something to tell the time with", "the thing I wear on my wrist", None),
    "Newspaper": ("something with today's news", "today's paper", "catch up on the news"),
    "Statue": ("a small sculpture", "the little sculpture", None),
    "Book": ("something to read", "the book I was reading", "read"),
    "AlarmClock": ("something to wake me up", "the thing that wakes me up", "set my alarm"),
    "CellPhone": ("something to make calls with", "my phone", "make a few calls"),
    "Pen": ("something to write with", "the thing I write with", "write a letter"),
    "Pencil": ("something to sketch with", "the thing I sketch with", "do some sketching"),
    "CD": ("a music disc", "my music disc", "listen to some music"),
    "BasketBall": ("a ball to shoot hoops with", "the ball for shooting hoops", None),
    "TeddyBear": ("something cuddly", "the stuffed bear", None),
    "BaseballBat": ("something to play baseball with", "the bat from the game", None),
    "ToiletPaper": ("a fresh roll", "the spare roll", None),
    "SoapBar": ("something to wash my hands with", "the soap I wash my hands with", None),
    "SoapBottle": ("a bottle of liquid soap", "the liquid soap", None),
    "Towel": ("something to dry off with after a bath", "the big towel for after a bath", None),
    "HandTowel": ("something to dry my hands with", "the small towel for my hands", None),
    "SprayBottle": ("something to clean surfaces with", "the cleaning spray", None),
    "Candle": ("something to light", "the thing I light in the evening", "relax by candlelight"),
    "Cloth": ("a rag for wiping", "the cleaning rag", None),
    "TissueBox": ("a box of tissues", "the box of tissues", None),
}
ROOM_TEXT = {"kitchen": "kitchen", "living_room": "living room", "bedroom": "bedroom", "bathroom": "bathroom",
             "corridor": "hallway"}

CLEAR = {
    "A": ["Pick up {x} and put it {p} {r}.", "Go to {x}, pick it up, and place it {p} {r}.",
          "Take {x} and put it {p} {r}."],
    "B": ["Pick up {x} and put it {p} {r}, then pick up {y} and put it {p2} {r2}.",
          "First pick up {x} and place it {p} {r}. Next, pick up {y} and place it {p2} {r2}."],
    "C": ["Open {c}, pick up {x}, put it in {c2}, and close {c2}.",
          "Open {c}. Then pick up {x} and put it inside {c2}. Finally, close {c2}."],
    "D": ["Open {c}, pick up {x}, put it {p} {r}, and then close {c2}.",
          "Open {c} and pick up {x}. Put it {p} {r}, then close {c2}."],
    "E": ["Pick up {x} and put it {pm} {m}, then pick up {m2} and put it {p} {r}.",
          "Pick up {x} and place it {pm} {m}. Then pick up {m2} and set it {p} {r}."],
    "F": ["Pick up {x} and put it {p} {r}, then pick up {y} and keep holding it.",
          "Take {x} and place it {p} {r}. After that, pick up {y} and hold on to it."],
    "H": ["Open {c}, then pick up {x} and put it in {c2}. Leave {c2} open.",
          "Open {c}, pick up {x}, and put it in {c2}; leave {c2} open."],
}
MEDIUM = {
    "A": ["Could you put {x} {p} {r}?", "Please move {x} over to {r}.", "Would you mind bringing {x} to {r}?",
          "Can you set {x} {p} {r} for me?", "{x} belongs {p} {r}; could you take care of that?"],
    "B": ["Could you put {x} {p} {r} and {y} {p2} {r2}?", "Please move {x} to {r}, and after that {y} to {r2}.",
          "I need {x} {p} {r} and {y} {p2} {r2}, please."],
    "C": ["Can you put {x} away in {c} and close it afterwards?",
          "Please store {x} in {c}; you'll have to open it first, and shut it when you're done."],
    "D": ["Could you get {x} out of {c}, put it {p} {r}, and shut {c2} again?",
          "Please take {x} from {c} to {r}, and close {c2} behind you."],
    "E": ["Please put {x} {pm} {m}, and then move {m2} to {r}.",
          "Could you drop {x} {pm} {m} and carry {m2} over to {r}?"],
    "F": ["Could you put {x} {p} {r} and then grab {y} for me?",
          "Please set {x} {p} {r}; after that, I'd like you to hold {y}."],
    "H": ["Could you open {c} and put {x} inside? You can leave it open.",
          "Please put {x} in {c} and leave {c2} open."],
}
VAGUE = {
    "A": ["I left {tx} somewhere in the {room}; please help me find it and leave it {p} {r}.",
          "Could you make sure there's {sx} {p} {r}?",
          "{tx} never seems to end up {p} {r}, where it belongs.",
          "I can never find {tx} when I need it. It should live {p} {r}."],
    "A_use": ["I'd like to {use} {seat} {r} later, so could you leave {sx} there?",
              "Later on I want to {use} {seat} {r}; I'll need {sx} there."],
    "B": ["Let's tidy up: {tx} goes {p} {r}, and {ty} belongs {p2} {r2}.",
          "Before I sit down, I'd like {tx} {p} {r} and {ty} {p2} {r2}.",
          "Things are all over the place in the {room}. {tx} should be {p} {r}, and I'd like {ty} {p2} {r2} too."],
    "C": ["{tx} should be kept in {c}, and please don't leave {c2} open.",
          "It's time to put {tx} away in {c}; make sure it's shut afterwards."],
    "D": ["I don't want {tx} in {c} any more; it should be {p} {r}. And don't leave {c2} open.",
          "I need {tx} out of {c} and {p} {r}. Please shut {c2} when you're done."],
    "E": ["{tx} should be kept {pm} {m}, and {m2} itself belongs {p} {r}.",
          "When you tidy up, {tx} goes {pm} {m}; then {m2} can go {p} {r}.",
          "I'm done with {tx} for now. Keep it {pm} {m}, and I'd like {m2} {p} {r}."],
    "F": ["{tx} should be {p} {r}. After that I'll need {sy}, so please keep it in hand.",
          "Once {tx} is {p} {r}, could you hold on to {sy} for me?"],
    "H": ["{tx} needs to go in {c}; just leave {c2} open afterwards.",
          "I'd like {tx} in {c}, and leave it open so I can check on it."],
}
PATTERN_DESC = {"A": "pick and place", "B": "two placements", "C": "open, put in, close",
                "D": "take out of a closed receptacle, close it", "E": "nest into a movable receptacle and carry it",
                "F": "place, then hold another", "H": "open and put in"}


def _cap(s: str) -> str:
    return s[:1].upper() + s[1:]


def _sentences(s: str) -> str:
    """Capitalise the first letter of every sentence."""
    out, up = [], True
    for ch in s:
        out.append(ch.upper() if up and ch.isalpha() else ch)
        if ch.isalpha():
            up = False
        if ch in ".?!":
            up = True
    return "".join(out)


def _fix_case(s: str) -> str:
    return s.replace("tv stand", "TV stand").replace(" cd", " CD").replace("the cd", "the CD")


# ---- scene facts --------------------------------------------------------------------------------------------------


class SceneInfo:
    """Ground-truth facts the drafting needs: categories, rooms, initial parents and positions, names."""

    def __init__(self, env: DynaEnv, *, house_wide: bool = False):
        self.env = env
        sc = env.scene
        self.scene, self.cat, self.grid = sc, sc.catalog, sc.grid
        self.house = sc.spec.category == "house"
        # a name must be unique in its room (v1-v3 houses: "the drawer in the bedroom") or, house_wide (the house
        # set, version 4), in the house: no method here grounds a room phrase (the rule planner drops it), and a
        # generated house has up to four bedrooms with the same furniture, so only a house-wide name is one object
        self.room_scope = self.house and not house_wide
        env.reset()
        w = env.world
        self.ids = [e.id for e in self.cat.entries.values() if e.role in ("carrier", "carried")]
        self.pos = {o: w.position(o) for o in self.ids}
        self.aabb = {o: env.rules.object_aabb(o) for o in self.ids}
        self.center = {o: (lo + hi) / 2 for o, (lo, hi) in self.aabb.items()}
        self.parent = dict(sc.parents)
        self.rooms = [(r.name, r.type, r.min, r.max) for r in sc.spec.rooms]
        self.room = {o: self.room_at(self.center[o]) for o in self.ids}
        anchors = [e.id for e in self.cat.entries.values() if e.role in ("carrier", "structure")
                   and e.category not in ("Wall", "Floor", "Ceiling")]
        self.anchors = [a for a in anchors if a in self.center or self._add_center(a)]
        self.ego_spawn = sc.spec.ego_spawn
        self.human_spawn = sc.spec.human_spawn
        # which carried object fits on/in which receptacle (size, clearance, room left) in the initial state
        recs = [o for o in self.ids if self.cat[o].surfaces]
        self._fits = {(o, r): w.free_spot(o, r) is not None for o in self.ids if self.cat[o].info.pickupable
                      for r in recs if r != o and can_place(self.category(o), self.category(r))}

    def fits(self, obj: str, rec: str) -> bool:
        return self._fits.get((obj, rec), False)

    def _add_center(self, oid: str) -> bool:
        lo, hi = self.env.rules.object_aabb(oid)
        self.center[oid] = (lo + hi) / 2
        self.room[oid] = self.room_at(self.center[oid])
        return True

    def room_at(self, p) -> str:
        for name, _, lo, hi in self.rooms:
            if lo[0] <= p[0] <= hi[0] and lo[1] <= p[1] <= hi[1]:
                return name
        return self.rooms[0][0]

    def room_text(self, room: str) -> str:
        rtype = next(t for n, t, _, _ in self.rooms if n == room)
        return ROOM_TEXT[rtype]

    def category(self, oid: str) -> str:
        return self.cat[oid].category

    def info(self, oid: str):
        return self.cat[oid].info

    def openable(self, oid: str) -> bool:
        return self.cat[oid].info.openable

    def is_receptacle(self, oid: str) -> bool:
        return bool(self.cat[oid].surfaces)

    def same_scope(self, oid: str) -> list[str]:
        """Objects of the same category in the naming scope (the scene; the room in a v1-v3 house)."""
        c = self.category(oid)
        return [o for o in self.ids
                if self.category(o) == c and (not self.room_scope or self.room[o] == self.room[oid])]

    def unique(self, oid: str) -> bool:
        return len(self.same_scope(oid)) == 1

    def distinct(self, oid: str) -> bool:
        """Unique, or a carried object told from its twins by the receptacle it starts on/in."""
        if self.unique(oid):
            return True
        p = self.parent.get(oid)
        return (self.cat[oid].role == "carried" and p is not None and self.unique(p)
                and all(self.parent.get(o) != p for o in self.same_scope(oid) if o != oid))

    def twins(self, oid: str) -> list[str]:
        return [o for o in self.ids if o != oid and self.category(o) == self.category(oid)]

    def anchor_of(self, oid: str) -> str | None:
        """The nearest uniquely named piece of furniture of another category (for 'the counter next to the sink')."""
        best, bd = None, 1e9
        for a in self.anchors:
            if a == oid or self.category(a) == self.category(oid) or not self._unique_any(a):
                continue
            if self.house and self.room[a] != self.room[oid]:
                continue
            d = float(np.hypot(*(self.center[a][:2] - self.center[oid][:2])))
            if d < bd:
                best, bd = a, d
        return best

    def _unique_any(self, oid: str) -> bool:
        c = self.category(oid)
        return sum(1 for a in self.anchors if self.category(a) == c
                   and (not self.room_scope or self.room[a] == self.room[oid])) == 1

    def nameable(self, oid: str) -> bool:
        if self.unique(oid):
            return True
        if self.cat[oid].role != "carrier":
            return False
        mine = self.anchor_of(oid)
        return mine is not None and all(self.anchor_of(o) != mine for o in self.same_scope(oid) if o != oid)

    def chain(self, parent: dict, oid: str) -> list[str]:
        out, cur = [], oid
        while cur in parent:
            cur = parent[cur]
            out.append(cur)
        return out

    def top(self, parent: dict, oid: str) -> str:
        """The furniture ``oid`` is on or in, through its receptacles (itself for furniture)."""
        return ([oid, *self.chain(parent, oid)])[-1]

    def hdist(self, p, oid: str) -> float:
        lo, hi = self.aabb[oid]
        q = np.clip(p[:2], lo[:2], hi[:2])
        return float(np.hypot(*(p[:2] - q)))


class Namer:
    """Natural-language references to scene objects, per instruction level."""

    def __init__(self, info: SceneInfo, rng):
        self.info, self.rng = info, rng

    def noun(self, oid: str, level: str) -> str:
        c = self.info.category(oid)
        text = CATEGORIES[c].text
        if level != "clear" and c in SYNONYM and self.rng.random() < 0.5:
            text = SYNONYM[c]
        return {"cd": "CD", "tv stand": "TV stand"}.get(text, text)

    def short(self, oid: str, level: str) -> str:
        """A second mention: 'the cabinet' (the first mention said which one)."""
        return f"the {self.noun(oid, level)}"

    def ref(self, oid: str, level: str, *, mine: bool = False) -> str:
        info = self.info
        c = info.category(oid)
        det = "my" if mine and c in PERSONAL else "the"
        s = f"{det} {self.noun(oid, level)}"
        if not info.unique(oid) and info.cat[oid].role == "carried":
            p = info.parent[oid]
            s += f" from the {self.noun(p, level)}"  # told apart by where it starts
        elif not info.unique(oid):
            a = info.anchor_of(oid)
            s += f" next to the {self.noun(a, level)}"
        if info.house and sum(info.category(o) == c for o in info.ids) > 1:
            s += f" in the {info.room_text(info.room[oid])}"  # a house: which room's one
        return s

    def prep(self, rec: str) -> str:
        return "on" if self.info.info(rec).receptacle == "on" else "in"

    def hint(self, oid: str, which: str) -> str:
        c = self.info.category(oid)
        some, the, _ = HINTS.get(c, (f"the {CATEGORIES[c].text}",) * 2 + (None,))
        s = some if which == "some" else the
        if not self.info.unique(oid) and self.info.cat[oid].role == "carried":
            s += f" from the {self.noun(self.info.parent[oid], 'vague')}"
        elif self.info.house and sum(self.info.category(o) == c for o in self.info.ids) > 1:
            s += f" in the {self.info.room_text(self.info.room[oid])}"
        return _fix_case(s)


# ---- drafts -----------------------------------------------------------------------------------------------------


@dataclass
class Draft:
    pattern: str
    roles: dict  # X, Y, R, R2, C, M -> ids
    subgoals: list
    targets: dict
    goal: list
    disps: list = field(default_factory=list)  # dicts: trigger, kind, object, actions, moved, dest, src
    ego: tuple = ()
    human: tuple = ()


def subgoal_ids(draft: Draft, sg) -> list[str]:
    return [draft.targets[c] for c in sg[1:]]


def apply_subgoal(info: SceneInfo, state: dict, verb: str, ids: list[str]) -> None:
    parent, opened = state["parent"], state["opened"]
    if verb == "Open":
        opened.add(ids[0])
    elif verb == "Close":
        opened.discard(ids[0])
    elif verb == "Pick":
        for a in info.chain(parent, ids[0]):
            if info.openable(a):
                opened.add(a)
        parent.pop(ids[0], None)
        state["held"] = ids[0]
    elif verb == "Put":
        for a in [ids[1], *info.chain(parent, ids[1])]:
            if info.openable(a):
                opened.add(a)
        parent[ids[0]] = ids[1]
        state["held"] = None


def state_at(info: SceneInfo, draft: Draft, k: int, disps: list) -> dict:
    """Symbolic state after the earlier displacements and the first k sub-goals."""
    state = {"parent": dict(info.parent), "opened": set(), "held": None}
    for d in disps:
        state["parent"][d["moved"]] = d["dest"]
    for sg in draft.subgoals[:k]:
        apply_subgoal(info, state, sg[0], subgoal_ids(draft, sg))
    return state


def human_pick(info: SceneInfo, state: dict, obj: str) -> list[tuple[str, str]]:
    """GoToObject/open what encloses ``obj``, pick it up, close what was opened."""
    enc = [a for a in info.chain(state["parent"], obj) if info.openable(a) and a not in state["opened"]]
    acts = []
    for a in reversed(enc):
        acts += [("GoToObject", a), ("OpenObject", a)]
    acts += [("GoToObject", obj), ("PickupObject", obj)]
    for a in enc:
        acts += [("GoToObject", a), ("CloseObject", a)]
    return acts


def human_put(info: SceneInfo, state: dict, dest: str) -> list[tuple[str, str]]:
    enc = [a for a in [dest, *info.chain(state["parent"], dest)] if info.openable(a) and a not in state["opened"]]
    if enc and enc[0] != dest:
        return []  # the destination sits inside something closed: not used
    if enc:
        return [("GoToObject", dest), ("OpenObject", dest), ("PutObject", dest), ("CloseObject", dest)]
    return [("GoToObject", dest), ("PutObject", dest)]


class Drafter:
    """Draws candidate tasks for one scene."""

    def __init__(self, info: SceneInfo, rng, *, dupes: bool = False, memory: dict | None = None, version: int = 1):
        # version: the benchmark_version the tasks are written with: 1 (v1's properties) or DYNA_V2 (Dyna v2's)
        self.info, self.rng, self.version = info, rng, version
        # what earlier tasks of this scene used (shared between a scene's drafters): objects and task signatures
        self.memory = memory if memory is not None else {"objects": Counter(), "tasks": set()}
        self.relax = False  # True: objects may repeat (signatures never)
        info_ = info
        self.pickable = [o for o in info_.ids if info_.info(o).pickupable
                         and (info_.unique(o) or dupes and info_.distinct(o))]
        self.receptacles = [o for o in info_.ids if info_.is_receptacle(o) and info_.nameable(o)
                            and info_.category(o) not in NEVER_DEST]
        self.closables = [o for o in self.receptacles if info_.openable(o)]
        self.movables = [o for o in self.pickable if info_.category(o) in MOVABLE and info_.is_receptacle(o)]

    def pick(self, seq):
        seq = list(seq)
        return seq[int(self.rng.integers(len(seq)))] if seq else None

    # -- roles ---------------------------------------------------------------------------------------------------

    def _rec_for(self, x: str, exclude=(), *, carriers_only=False, same_room=None) -> str | None:
        info = self.info
        if same_room is None:
            same_room = not info.house  # a house task may carry things between rooms
        cands = [r for r in self.receptacles if r != x and r not in exclude and r != info.parent.get(x)
                 and info.fits(x, r) and x not in info.chain(info.parent, r)
                 and (not carriers_only or info.cat[r].role == "carrier")
                 and (not same_room or info.room[r] == info.room[x])]
        return self.pick(cands)

    def draft(self, pattern: str, need: dict) -> Draft | None:
        """A pattern filled with objects; ``need`` may ask for a role inside a movable receptacle (mr)."""
        info = self.info
        inside_m = {o for o in self.pickable if any(info.category(a) in MOVABLE for a in info.chain(info.parent, o))}
        in_closed = {o for o in self.pickable if any(info.openable(a) and info.cat[a].role == "carrier"
                                                     for a in info.chain(info.parent, o))}

        def choose(role, pool):
            pool = [o for o in pool if o not in used]
            if need.get("inside_m") == role:
                pool = [o for o in pool if o in inside_m]
            o = self.pick(pool)
            if o is not None:
                used.add(o)
            return o

        used: set[str] = set()
        P = self.pickable
        r = {}
        if pattern in ("A", "F", "B"):
            r["X"] = choose("X", P)
            if r["X"] is None:
                return None
            r["R"] = self._rec_for(r["X"])
            if pattern in ("B", "F"):
                r["Y"] = choose("Y", [o for o in P if o != r["R"] and o not in info.chain(info.parent, r["X"])
                                      and r["X"] not in info.chain(info.parent, o)])
                if r["Y"] is None:
                    return None
            if pattern == "B":
                r["R2"] = self._rec_for(r["Y"], exclude=(r["X"], r["R"]))
        elif pattern in ("C", "H"):
            r["C"] = self.pick([c for c in self.closables if info.cat[c].role == "carrier" or self.rng.random() < 0.5])
            if r["C"] is None:
                return None
            used.add(r["C"])
            r["X"] = choose("X", [o for o in P if info.fits(o, r["C"])
                                  and r["C"] not in info.chain(info.parent, o) and o != r["C"]
                                  and info.room[o] == info.room[r["C"]]])
        elif pattern == "D":
            r["X"] = choose("X", [o for o in P if o in in_closed])
            if r["X"] is None:
                return None
            r["C"] = next(a for a in info.chain(info.parent, r["X"]) if info.openable(a)
                          and info.cat[a].role == "carrier")
            r["R"] = self._rec_for(r["X"], exclude=(r["C"],))
        elif pattern == "E":
            r["M"] = choose("M", self.movables)
            if r["M"] is None:
                return None
            r["X"] = choose("X", [o for o in P if o != r["M"] and info.fits(o, r["M"])
                                  and info.parent.get(o) != r["M"] and r["M"] not in info.chain(info.parent, o)
                                  and o not in info.chain(info.parent, r["M"])
                                  and info.room[o] == info.room[r["M"]]])
            if r["X"] is None:
                return None
            r["R"] = self._rec_for(r["M"], exclude=(r["X"],), carriers_only=True)
        if any(v is None for v in r.values()):
            return None
        if not self.relax and any(self.memory["objects"][r[k]] for k in ("X", "Y") if k in r):
            return None
        X, Y, R, R2, C, M = (r.get(k) for k in ("X", "Y", "R", "R2", "C", "M"))
        cat = info.category
        sub = {
            "A": lambda: [["Pick", cat(X)], ["Put", cat(X), cat(R)]],
            "B": lambda: [["Pick", cat(X)], ["Put", cat(X), cat(R)], ["Pick", cat(Y)], ["Put", cat(Y), cat(R2)]],
            "C": lambda: [["Open", cat(C)], ["Pick", cat(X)], ["Put", cat(X), cat(C)], ["Close", cat(C)]],
            "D": lambda: [["Open", cat(C)], ["Pick", cat(X)], ["Put", cat(X), cat(R)], ["Close", cat(C)]],
            "E": lambda: [["Pick", cat(X)], ["Put", cat(X), cat(M)], ["Pick", cat(M)], ["Put", cat(M), cat(R)]],
            "F": lambda: [["Pick", cat(X)], ["Put", cat(X), cat(R)], ["Pick", cat(Y)]],
            "H": lambda: [["Open", cat(C)], ["Pick", cat(X)], ["Put", cat(X), cat(C)]],
        }[pattern]()
        targets = {}
        for v in r.values():
            if cat(v) in targets and targets[cat(v)] != v:
                return None
            targets[cat(v)] = v

        def on_in(o, rec):
            return {"object": o, ("on" if info.info(rec).receptacle == "on" else "in"): rec}

        goal = {
            "A": lambda: [on_in(X, R)],
            "B": lambda: [on_in(X, R), on_in(Y, R2)],
            "C": lambda: [on_in(X, C), {"object": C, "open": False}],
            "D": lambda: [on_in(X, R), {"object": C, "open": False}],
            "E": lambda: [on_in(X, M), on_in(M, R)],
            "F": lambda: [on_in(X, R), {"object": Y, "held": True}],
            "H": lambda: [on_in(X, C), {"object": C, "open": True}],
        }[pattern]()
        if self.signature(sub, targets) in self.memory["tasks"]:
            return None
        return Draft(pattern, r, sub, targets, goal)

    @staticmethod
    def signature(subgoals, targets) -> tuple:
        return tuple(tuple(sg) for sg in subgoals), tuple(sorted(targets.items()))

    def remember(self, draft: Draft) -> None:
        self.memory["tasks"].add(self.signature(draft.subgoals, draft.targets))
        for k in ("X", "Y"):
            if k in draft.roles:
                self.memory["objects"][draft.roles[k]] += 1

    # -- displacements -------------------------------------------------------------------------------------------

    def displacement(self, draft: Draft, kind: str, trig: str) -> dict | None:
        """One burst of the human for (kind, trigger) on a task-relevant object, or None if none fits."""
        info, r, p = self.info, draft.roles, draft.pattern
        nsub = len(draft.subgoals)
        # which role the human displaces, and after how many sub-goals (the symbolic state it acts in)
        options = []
        if trig == BEFORE:
            options += [("X", 0)]
            if p in ("B", "F"):
                options += [("Y", 0)]
            if p == "E" and kind in (OC, NO):
                options += [("M", 0)]
        elif trig == AFTER:
            if p in ("B", "F"):
                options += [("Y", 1), ("Y", 2)]
            if p in ("C", "D", "H"):
                options += [("X", 1)]
            if p == "E":
                options += [("M", 2)] if kind == MR else [("M", 1)]
        else:  # at_step: an object the ego handles only later
            if p in ("B", "F"):
                options += [("Y", 0)]
            if p in ("C", "H"):
                options += [("X", 0)]
        options = [o for o in options if o[1] < nsub]
        if not options:
            return None
        role, k = options[int(self.rng.integers(len(options)))]
        target = r[role]
        state = state_at(info, draft, k, draft.disps)
        parent = state["parent"]
        if kind == MR:
            if p == "E" and role == "M":
                moved, obj = r["M"], r["M"]
                if moved not in info.chain(parent, r["X"]):
                    return None
            else:
                ms = [a for a in info.chain(parent, target) if info.category(a) in MOVABLE]
                if not ms:
                    return None
                moved, obj = ms[-1], target
        else:
            moved, obj = target, target
        if moved == state["held"]:
            return None
        # receptacles the ego may be using when the burst comes (at_step: everything before the role's first use)
        ego_touch = set()
        if trig == AT:
            first = next(i for i, sg in enumerate(draft.subgoals) if target in subgoal_ids(draft, sg))
            for sg in draft.subgoals[:first]:
                for o in subgoal_ids(draft, sg):
                    ego_touch |= {o, *info.chain(parent, o)}
            if set(info.chain(parent, moved)) & ego_touch:
                return None
        goal_recs = {g.get("on") or g.get("in") for g in draft.goal if g["object"] in (obj, moved)}
        src = parent.get(moved)
        src_room = info.room.get(src, info.room[moved]) if src else info.room[moved]
        here = info.center[src] if src and parent.get(moved) != info.parent.get(moved) else info.pos[moved]
        cands = []
        for dest in info.ids:
            if any(dest in [t, *info.chain(parent, t)] for t in info.twins(obj) + info.twins(moved)):
                continue  # never next to a look-alike of what it moves
            if (dest == moved or dest in goal_recs or dest in ego_touch or not info.is_receptacle(dest)
                    or info.category(dest) in NEVER_DEST or moved in info.chain(parent, dest)
                    or dest == state["held"] or not info.fits(moved, dest)):
                continue
            carrier = info.cat[dest].role == "carrier"
            same_room = info.room[dest] == src_room
            d = info.hdist(here, dest)
            if kind == OC and carrier and not info.openable(dest) and dest != src and same_room and d >= 1.2:
                cands.append(dest)
            elif kind == NO and carrier and same_room and (dest == src or d <= 0.8) and self.version < DYNA_V2:
                cands.append(dest)
            elif (kind == NO and carrier and same_room and self.version >= DYNA_V2 and d <= V2_NEAR_M and src
                  and info.top(parent, dest) != info.top(parent, src)):
                cands.append(dest)  # v2: other furniture within 1.5 m, never the same piece
            elif kind == CR and info.openable(dest) and dest not in state["opened"] and dest != src and same_room:
                cands.append(dest)
            elif kind == MR and carrier and not info.openable(dest) and dest != src and same_room and d >= 1.0:
                cands.append(dest)
            elif kind == OR and carrier and not info.openable(dest) and not same_room:
                cands.append(dest)
        dest = self.pick(cands)
        if dest is None:
            return None
        put = human_put(info, state, dest)
        if not put:
            return None
        actions = human_pick(info, state, moved) + put
        if trig == BEFORE:
            trigger = {"before_start": True}
        elif trig == AFTER:
            trigger = {"after_subgoal": k}
        else:
            trigger = {"at_step": int(self.rng.integers(10, 31))}
        return {"trigger": trigger, "kind": kind, "object": obj, "actions": actions, "moved": moved, "dest": dest,
                "src": src}

    # -- poses ---------------------------------------------------------------------------------------------------

    def poses(self, near: str | None = None) -> tuple[tuple, tuple]:
        info, g = self.info, self.info.grid
        se, sh = g.cell_of(*info.ego_spawn[:2]), g.cell_of(*info.human_spawn[:2])
        reach = sorted(g.reachable(se))
        if near is not None:
            p = info.pos[near]
            ego_c = [c for c in reach if 1.0 <= np.hypot(*(np.array(g.center(*c)) - p[:2])) <= 2.25 and c != sh]
        else:
            ego_c = [c for c in reach if abs(c[0] - se[0]) + abs(c[1] - se[1]) <= 4 and c != sh]
        ec = self.pick(ego_c)
        hum_c = [c for c in reach if abs(c[0] - sh[0]) + abs(c[1] - sh[1]) <= 3
                 and abs(c[0] - ec[0]) + abs(c[1] - ec[1]) >= 2]
        hc = self.pick(hum_c) or sh
        eh = int(self.rng.choice([0, 90, 180, 270]))
        hh = int(self.rng.choice([0, 90, 180, 270]))
        return (*g.center(*ec), eh), (*g.center(*hc), hh)


# ---- language for a draft ------------------------------------------------------------------------------------------


def instructions(info: SceneInfo, draft: Draft, rng) -> dict:
    nm = Namer(info, rng)
    r, p = draft.roles, draft.pattern
    out = {}
    for level, table in (("clear", CLEAR), ("medium", MEDIUM), ("vague", VAGUE)):
        f = {}
        mine = level != "clear" and rng.random() < 0.6
        for role in ("X", "Y"):
            if role in r:
                f[role.lower()] = nm.ref(r[role], level, mine=mine)
                f["t" + role.lower()] = nm.hint(r[role], "the")
                f["s" + role.lower()] = nm.hint(r[role], "some")
        for role, key in (("R", "r"), ("R2", "r2"), ("C", "c"), ("M", "m")):
            if role in r:
                f[key] = nm.ref(r[role], level)
                f[key + "2"] = nm.short(r[role], level)
        if "R" in r:
            f["p"] = nm.prep(r["R"])
            f["seat"] = "on" if info.category(r["R"]) in SEATS else "at"
        if "R2" in r:
            f["p2"] = nm.prep(r["R2"])
        if "M" in r:
            f["pm"] = nm.prep(r["M"])
        f["room"] = info.room_text(info.room[r["X"]])
        choices = list(table[p])
        if level == "vague" and p == "A":
            use = HINTS.get(info.category(r["X"]), (None, None, None))[2]
            if use and info.category(r["R"]) in SEATS + TABLES:
                f["use"] = use
                choices = choices + table["A_use"] * 2
        tmpl = choices[int(rng.integers(len(choices)))]
        out[level] = _sentences(tmpl.format(**f))
    return out


def story(info: SceneInfo, draft: Draft) -> str:
    r = draft.roles
    parts = []
    for d in draft.disps:
        t = d["trigger"]
        when = ("before the ego starts" if "before_start" in t else
                f"after sub-goal {t['after_subgoal']}" if "after_subgoal" in t else f"at ego step {t['at_step']}")
        src = d["src"] or "?"
        if d["kind"] == MR:
            what = f"carries {d['moved']} (with {d['object']}) from {src} to {d['dest']}" if d["moved"] != d["object"] \
                else f"carries {d['moved']} (with {r['X']} in it) from {src} to {d['dest']}"
        elif d["kind"] == CR:
            what = f"shuts {d['object']} away in {d['dest']} (from {src})"
        elif d["kind"] == NO:
            what = (f"shifts {d['object']} to another spot on {src}" if src == d["dest"] else
                    f"shifts {d['object']} a short way, from {src} to {d['dest']}")
        elif d["kind"] == OR:
            what = (f"carries {d['object']} from {src} in the {info.room_text(info.room[src])} to {d['dest']} in the "
                    f"{info.room_text(info.room[d['dest']])}")
        else:
            what = f"moves {d['object']} from {src} to {d['dest']}"
        parts.append(f"{when} the human {what}")
    sgs = "; ".join(" ".join(sg) for sg in draft.subgoals)
    return f"{PATTERN_DESC[draft.pattern]} ({sgs}); " + "; ".join(parts) + "."


# ---- composing and checking -------------------------------------------------------------------------------------


class _Recorder(Episode):
    """An Episode that records, per burst, where the displaced objects were before and after it."""

    def __init__(self, env, task, **kw):
        self.moves: dict[int, dict] = {}
        super().__init__(env, task, **kw)

    def _fire(self, due) -> None:
        w = self.env.world
        due_now = [i for i in self._pending if due(self.task.external_agent[i].trigger)]
        before = {i: w.position(self.task.external_agent[i].object) for i in due_now}
        super()._fire(due)
        for i in due_now:
            o = self.task.external_agent[i].object
            self.moves[i] = {"before": before[i], "after": w.position(o), "parent": w.parent.get(o),
                             "closed": w.enclosing_closed(o), "held": o in w.holder}


def instrumented_replay(env: DynaEnv, task):
    """replay_expert's loop over a recording Episode."""
    ep = _Recorder(env, task)
    for block in task.expert:
        for name, oid in block:
            ep.step(Action(name) if name in LOOKS else Action(name, object_id=oid), privileged=True)
        ep.subgoal_done()
    ep.step(Action("Done"))
    return ep.finish("expert", 0, "clear"), ep.moves


def trigger_key(t: dict) -> str:
    return ("before_start" if t.get("before_start") else
            f"after_subgoal {t['after_subgoal']}" if t.get("after_subgoal") else f"at_step {t['at_step']}")


def task_data(tid: str, info: SceneInfo, draft: Draft, instr: dict, *, common: bool, version: int = 1) -> dict:
    d = {"id": tid}
    if not common:
        d.update(benchmark_version=version, scene=info.scene.name, category=info.scene.spec.category)
    d["ego"] = {"position": list(draft.ego[:2]), "heading_deg": draft.ego[2]}
    d["human"] = {"position": list(draft.human[:2]), "heading_deg": draft.human[2]}
    d["instructions"] = instr
    d["subgoals"] = draft.subgoals
    d["targets"] = draft.targets
    d["external_agent"] = [{"trigger": x["trigger"], "kind": x["kind"], "object": x["object"],
                            "actions": [list(a) for a in x["actions"]]} for x in draft.disps]
    d["goal"] = [_class_goal(g, info) for g in draft.goal] if version >= DYNA_V2 else draft.goal
    d["expert"] = [[] for _ in draft.subgoals]
    return d


def _class_goal(g: dict, info: SceneInfo) -> dict:
    """Dyna v2's goal names the receptacle's category where the scene has more than one of it (the instruction
    does not say which counter; spec.GoalCondition)."""
    key = "on" if "on" in g else "in" if "in" in g else None
    if key is None:
        return g
    c = info.category(g[key])
    many = sum(e.category == c for e in info.scene.catalog.entries.values()) > 1
    return {**g, key: c} if many else g


def _full(d: dict, info: SceneInfo, version: int = 1) -> dict:
    full = dict(d)
    full.setdefault("benchmark_version", version)
    full.setdefault("scene", info.scene.name)
    full.setdefault("category", info.scene.spec.category)
    return full


def try_compose(env: DynaEnv, info: SceneInfo, data: dict, draft: Draft, steps_range, *, version: int = 1,
                accept=None) -> tuple[dict, str] | None:
    """Compose the expert, replay it with recording, check every burst; returns (data, reason). ``accept``:
    ``accept(env, task, result)`` -> "" or why a candidate that passed every check is still refused."""
    try:
        task = parse_task(_full(data, info, version), data["id"])
        check_against_scene(task, env.scene)
        blocks, steps = compose_expert(env, task)
    except (ExpertError, TaskError, ValueError) as e:
        return None, f"compose: {e}"
    data = dict(data)
    data["expert"] = [[list(a) for a in b] for b in blocks]
    data["expert_steps"] = steps
    if not steps_range[0] <= steps <= steps_range[1]:
        return None, f"steps {steps}"
    task = parse_task(_full(data, info, version), data["id"])
    res, moves = instrumented_replay(env, task)
    if not res.success or res.steps != steps:
        return None, f"replay success={res.success} steps={res.steps}/{steps}"
    if len(res.bursts) != len(draft.disps) or not all(b["ok"] for b in res.bursts):
        return None, f"bursts {[(b['ok'], b['reason']) for b in res.bursts]}"
    for i, d in enumerate(draft.disps):
        m = moves.get(i)
        if m is None or m["held"]:
            return None, "burst did not happen"
        dist3 = float(np.linalg.norm(m["after"] - m["before"]))
        dist2 = float(np.hypot(*(m["after"][:2] - m["before"][:2])))
        k = d["kind"]
        if k == OC and dist2 < 1.0:
            return None, f"other_carrier moved only {dist2:.2f} m"
        if k == NO and not 0.15 <= dist3 <= (1.1 if version < DYNA_V2 else V2_NEAR_M):
            return None, f"near_original moved {dist3:.2f} m"
        if k == CR and m["closed"] != d["dest"]:
            return None, "closed_receptacle: not shut in"
        if k == MR and dist2 < 0.8:
            return None, f"moved_receptacle moved only {dist2:.2f} m"
        if k == OR and info.room_at(m["after"]) == info.room_at(m["before"]):
            return None, "other_room: same room"
    why = accept(env, task, res) if accept is not None else ""
    if why:
        return None, why
    seen = {(b["kind"], b["object"]): b["seen_ticks"] > 0 for b in res.bursts}  # (kind, object) is unique
    for x in data["external_agent"]:
        x["seen_in_expert_run"] = seen[(x["kind"], x["object"])]
    return data, ""


# ---- YAML ---------------------------------------------------------------------------------------------------------


def _num(v: float) -> str:
    return repr(round(float(v), 4))


def expert_lines(subgoals, blocks) -> list[str]:
    """The ``expert`` key as the task files write it: a comment per sub-goal, a wrapped flow list per block (what
    ``hitmem tasks compose`` writes into a user's file too)."""
    out = ["expert:  # one block per sub-goal"]
    for sg, block in zip(subgoals, blocks, strict=True):
        lines = _pairs(block, indent=len("  - "))
        out.append(f"  # [{', '.join(sg)}]")
        out.append("  - " + lines[0])
        out += lines[1:]
    return out


def _pairs(acts, indent: int, width: int = 118) -> list[str]:
    """A flow list of [Verb, id] pairs, wrapped to ``width``; continuation lines are indented past the '['."""
    items = [f"[{a}, {b}]" for a, b in acts]
    lines, cur = [], "["
    for i, it in enumerate(items):
        piece = it + ("]" if i == len(items) - 1 else ",")
        if len(cur) + len(piece) + indent + 1 > width and cur != "[":
            lines.append(cur.rstrip())
            cur = " " + piece + " "
        else:
            cur += piece + " "
    lines.append(cur.rstrip())
    if not items:
        return ["[]"]
    return [lines[0]] + [" " * indent + ln for ln in lines[1:]]


def _flow_map(d: dict) -> str:
    parts = []
    for k, v in d.items():
        key = f'"{k}"' if k in ("on", "off", "yes", "no") else k
        val = ("true" if v else "false") if isinstance(v, bool) else (
            f"[{', '.join(_num(x) for x in v)}]" if isinstance(v, list) else str(v))
        parts.append(f"{key}: {val}")
    return "{" + ", ".join(parts) + "}"


def dump_task(data: dict, include: list[str] | None) -> str:
    out = []
    if include:
        out.append(f"include: [{', '.join(include)}]")
    out.append(f"id: {data['id']}")
    for k in ("benchmark_version", "scene", "category"):
        if k in data:
            out.append(f"{k}: {data[k]}")
    for agent in ("ego", "human"):
        out.append(f"{agent}: {_flow_map(data[agent])}")
    out.append("instructions:")
    for lv in ("clear", "medium", "vague"):
        out.append(f"  {lv}: {json.dumps(data['instructions'][lv])}")
    out.append("subgoals:")
    for sg in data["subgoals"]:
        out.append(f"  - [{', '.join(sg)}]")
    out.append("targets: {" + ", ".join(f"{k}: {v}" for k, v in data["targets"].items()) + "}")
    out.append("external_agent:")
    for x in data["external_agent"]:
        out.append(f"  - trigger: {_flow_map(x['trigger'])}")
        out.append(f"    kind: {x['kind']}")
        out.append(f"    object: {x['object']}")
        lines = _pairs(x["actions"], indent=len("    actions: "))
        out.append("    actions: " + lines[0])
        out += lines[1:]
        out.append(f"    seen_in_expert_run: {'true' if x['seen_in_expert_run'] else 'false'}")
    out.append("goal:")
    for g in data["goal"]:
        out.append(f"  - {_flow_map(g)}")
    out += expert_lines(data["subgoals"], data["expert"])
    out.append(f"expert_steps: {data['expert_steps']}")
    out.append(f"notes: {json.dumps(data['notes'])}")
    return "\n".join(out) + "\n"


# ---- per unit -------------------------------------------------------------------------------------------------------


@dataclass
class Row:
    tid: str
    pattern: str
    nsub: int
    disps: list  # (kind, trigger key, seen)
    steps: int
    tries: int


def _rng(unit: str):
    return np.random.default_rng([SEED, zlib.crc32(unit.encode())])


PATTERNS_FOR = {BEFORE: ["A", "A", "A", "A", "B", "C", "D", "E", "F", "H"],
                AFTER: ["B", "B", "C", "D", "E", "E", "F", "H"],
                AT: ["B", "B", "C", "F", "H"]}


def draw_task(env, info: SceneInfo, drafter: Drafter, tid: str, kind: str, trig: str, *, steps_range,
              common: bool, patterns=None, near_ego=False, second=True, lead=None, accept=None):
    """Draw candidates for one (kind, trigger) slot until one composes and checks; None after MAX_TRIES."""
    rng = drafter.rng
    pats = patterns or (V2_PATTERNS if drafter.version >= DYNA_V2 else PATTERNS_FOR)[trig]
    why = Counter()
    for attempt in range(1, MAX_TRIES + 1):
        drafter.relax = attempt > MAX_TRIES // 2
        pat = pats[int(rng.integers(len(pats)))]
        if kind == MR and pat == "E" and trig == BEFORE:
            pat = "A"
        need = {}
        if kind == MR and not (pat == "E" and trig == AFTER):
            need["inside_m"] = "Y" if (pat in ("B", "F") and trig != BEFORE) else "X"
        draft = drafter.draft(pat, need)
        if draft is None:
            why[f"no {pat} draft"] += 1
            continue
        d = drafter.displacement(draft, kind, trig)
        if d is None:
            why[f"no {kind} for {pat}"] += 1
            continue
        if trig != BEFORE and (lead or second and pat == "B" and rng.random() < 0.35):
            first = drafter.displacement(draft, lead or drafter.pick([OC, NO, CR]), BEFORE)
            if lead and first is None:
                why[f"no lead {lead}"] += 1
                continue
            if first is not None and first["object"] != d["object"] and first["moved"] != d["moved"]:
                draft.disps.append(first)
                d = drafter.displacement(draft, kind, trig)  # redraw against the state after the first burst
                if d is None or d["object"] == first["object"]:
                    draft.disps = []
                    why["no second displacement"] += 1
                    continue
            elif lead:
                why[f"lead {lead} clashes"] += 1
                continue
        draft.disps.append(d)
        draft.ego, draft.human = drafter.poses(draft.roles["X"] if near_ego else None)
        instr = instructions(info, draft, rng)
        data = task_data(tid, info, draft, instr, common=common, version=drafter.version)
        data, reason = try_compose(env, info, data, draft, steps_range, version=drafter.version, accept=accept)
        if data is None:
            why[reason.split(":")[0] if reason.startswith(("compose", "bursts")) else reason.split(" ")[0]] += 1
            if VERBOSE:
                print(f"  {tid} try {attempt}: {pat} {kind}@{trig}: {reason}", flush=True)
            continue
        data["notes"] = _cap(story(info, draft))
        drafter.remember(draft)
        return data, draft, attempt
    print(f"  {tid}: no candidate for ({kind}, {trig}) in {MAX_TRIES} tries: {dict(why.most_common(6))}", flush=True)
    return None


def draw_slot(env, info, drafters, tid, kind, trig, **kw):
    """The planned (kind, trigger); else the same with look-alike targets allowed; else the same kind under
    another trigger; else another kind."""
    tries = [(kind, trig)] + [(kind, t) for t in (BEFORE, AFTER, AT) if t != trig]
    tries += [(k, trig) for k in (OC, NO, CR) if k != kind]
    for n, (k, t) in enumerate(tries):
        for tier, drafter in enumerate(drafters):
            got = draw_task(env, info, drafter, tid, k, t, **kw)
            if got is not None:
                if n or tier:
                    print(f"  {tid}: drafted as ({k}, {t}){' with look-alike targets allowed' if tier else ''} "
                          f"(planned ({kind}, {trig}))", flush=True)
                return got
    raise RuntimeError(f"{tid}: no task could be drafted")


def verify(env, path: Path, data: dict) -> None:
    task = load_task_file(path)
    check_against_scene(task, env.scene)
    res = replay_expert(env, task)
    if not res.success or res.steps != task.expert_steps:
        raise RuntimeError(f"{path}: replay success={res.success} steps={res.steps} expected {task.expert_steps}")
    seen = {(b["kind"], b["object"]): b["seen_ticks"] > 0 for b in res.bursts}
    for d in task.external_agent:
        key = (d.kind, d.object)
        if seen.get(key) != d.seen_in_expert_run:
            raise RuntimeError(f"{path}: seen_in_expert_run differs on replay for {key}")


def _row(tid, draft, data, tries) -> Row:
    return Row(tid, draft.pattern, len(data["subgoals"]),
               [(x["kind"], trigger_key(x["trigger"]), x["seen_in_expert_run"]) for x in data["external_agent"]],
               data["expert_steps"], tries)


def gen_scene(scene: str) -> list[Row]:
    rng = _rng(scene)
    env = DynaEnv(scene, render_rgb=False)
    info = SceneInfo(env)
    memory = {"objects": Counter(), "tasks": set()}
    drafters = [Drafter(info, rng, memory=memory), Drafter(info, rng, dupes=True, memory=memory)]
    kinds = list(KIND_PLAN[scene])
    trigs = [BEFORE, BEFORE, BEFORE, AFTER, AT if scene in AT_STEP_SCENES else AFTER]
    order = rng.permutation(5)
    trigs = [trigs[i] for i in order]
    out_dir = TASKS / "dyna" / scene
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "_common.yaml").write_text(
        f"# Shared fields of the {scene} Dyna tasks (pulled in by each task with include:).\n"
        f"benchmark_version: 1\nscene: {scene}\ncategory: {env.scene.spec.category}\n")
    rows = []
    for k, (kind, trig) in enumerate(zip(kinds, trigs, strict=True), start=1):
        tid = f"{scene}_t{k}"
        data, draft, tries = draw_slot(env, info, drafters, tid, kind, trig, steps_range=ROOM_STEPS, common=True)
        path = out_dir / f"{tid}.yaml"
        path.write_text(dump_task(data, ["_common.yaml"]))
        verify(env, path, data)
        rows.append(_row(tid, draft, data, tries))
    env.close()
    return rows


def gen_house(house: str) -> list[Row]:
    rng = _rng(house)
    env = DynaEnv(house, render_rgb=False)
    info = SceneInfo(env)
    memory = {"objects": Counter(), "tasks": set()}
    drafters = [Drafter(info, rng, memory=memory), Drafter(info, rng, dupes=True, memory=memory)]
    out_dir = TASKS / "houses_v1"
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = []
    # t1: the human carries a target to another room before the ego starts; t2: the same, and later it carries
    # the next target away too
    for k, trig in enumerate([BEFORE, AFTER], start=1):
        tid = f"{house}_t{k}"
        data, draft, tries = draw_slot(env, info, drafters, tid, OR, trig, steps_range=HOUSE_STEPS, common=False,
                                       second=False, lead=OR if trig != BEFORE else None)
        path = out_dir / f"{tid}.yaml"
        path.write_text(dump_task(data, None))
        verify(env, path, data)
        rows.append(_row(tid, draft, data, tries))
    env.close()
    return rows


def gen_smoke(category: str) -> list[Row]:
    scene = SMOKE_SCENES[category]
    rng = _rng(f"smoke_{category}")
    env = DynaEnv(scene, render_rgb=False)
    info = SceneInfo(env)
    drafters = [Drafter(info, rng)]
    out_dir = TASKS / "smoke"
    out_dir.mkdir(parents=True, exist_ok=True)
    tid = f"smoke_{category}"
    data, draft, tries = draw_slot(env, info, drafters, tid, SMOKE_KINDS[category], BEFORE, steps_range=SMOKE_STEPS,
                                   common=False, patterns=["A"], near_ego=True, second=False)
    path = out_dir / f"{tid}.yaml"
    path.write_text(dump_task(data, None))
    verify(env, path, data)
    env.close()
    return [_row(tid, draft, data, tries)]


def units() -> list[str]:
    return ROOM_SCENES + HOUSES + [f"smoke_{c}" for c in SMOKE_SCENES]


def run_unit(unit: str) -> list[Row]:
    if unit in ROOM_SCENES:
        return gen_scene(unit)
    if unit in HOUSES:
        return gen_house(unit)
    if unit.startswith("smoke_") and unit[len("smoke_"):] in SMOKE_SCENES:
        return gen_smoke(unit[len("smoke_"):])
    raise SystemExit(f"--only: unknown unit '{unit}' (one of {', '.join(units())}, smoke)")


def summary(rows: list[Row], seconds: float, label: str = "dyna") -> str:
    lines = [f"{'task':22s} {'pat':3s} {'sg':>2s}  {'steps':>5s} {'tries':>5s}  displacements (kind @ trigger, seen)"]
    for r in rows:
        ds = "; ".join(f"{k} @ {t}, {'seen' if s else 'unseen'}" for k, t, s in r.disps)
        lines.append(f"{r.tid:22s} {r.pattern:3s} {r.nsub:2d}  {r.steps:5d} {r.tries:5d}  {ds}")
    kinds = Counter(k for r in rows for k, _, _ in r.disps)
    trigs = Counter(t.split()[0] for r in rows for _, t, _ in r.disps)
    dyna = [r for r in rows if not r.tid.startswith(("smoke_", "house_"))]
    kd = Counter(k for r in dyna for k, _, _ in r.disps)
    td = Counter(t.split()[0] for r in dyna for _, t, _ in r.disps)
    lines.append("")
    lines.append(f"all {len(rows)} tasks, {sum(len(r.disps) for r in rows)} displacements: kinds {dict(kinds)}; "
                 f"triggers {dict(trigs)}; seen {sum(s for r in rows for _, _, s in r.disps)}")
    lines.append(f"{label} {len(dyna)} tasks: kinds {dict(kd)}; triggers {dict(td)}; "
                 f"sub-goals {dict(sorted(Counter(r.nsub for r in dyna).items()))}; "
                 f"steps min/median/max {min((r.steps for r in dyna), default=0)}/"
                 f"{int(np.median([r.steps for r in dyna])) if dyna else 0}/{max((r.steps for r in dyna), default=0)}")
    lines.append(f"generation time {seconds:.1f} s")
    return "\n".join(lines)


# ---- hitmem tasks draft: a task set for any scene, with benchmark v2's properties ----------------------------

V2_PATTERNS = {BEFORE: ["B", "C", "D", "E", "F", "H"], AFTER: ["B", "B", "C", "D", "E", "E", "F", "H"],
               AT: ["B", "B", "C", "F", "H"]}  # 3-5 sub-goals: v1's two-sub-goal pick-and-place (A) is left out
V2_STEPS = (36, 250)  # expert steps per task; v2 wants a median of 40 or more (the probe reports it)
# a picked target shows this many pixels from some standing pose: perception keeps masks from 25 px, but its
# size term is 0.5 at 40 px and 0.99 at 100 (perception/noise.py); with 40 here the fresh-oracle probe missed
# 14 of the 25 tasks it failed on a target whose best view was 40-94 px
V2_MIN_PX = 100
V2_KINDS = (OC, NO, CR, MR, OC, CR, NO, MR)
V2_TRIGGERS = (BEFORE, AFTER, BEFORE, AT, AFTER, BEFORE)


def v2_accept(env: DynaEnv, task, res, *, out_of_sight: bool) -> str:
    """Why a composed candidate misses v2's properties, "" when it has them: ``out_of_sight`` asks for a move
    that a look at the old place cannot see; every picked target must be perceivable where the expert comes for
    it (``probes.target_views`` >= V2_MIN_PX, the same measure ``hitmem tasks probe`` explains failures with);
    and the human's moves must not meet the goal by themselves (the ``nothing`` probe fails: a class goal, "the
    mug on a counter top", is met by a mug the human carries to the bathroom's counter: house_6r_2_v5_t3 as first
    drafted)."""
    from .probes import run_nothing, target_views

    if out_of_sight and all(b["seen_from_source"] for b in res.bursts):
        return "in sight of the old place"
    if run_nothing(env, task).success:
        return "solved by doing nothing"
    views = target_views(env, task)
    low = sorted(o for o, px in views.items() if px < V2_MIN_PX)
    return f"not perceivable: {low[0]} {views[low[0]]} px" if low else ""


# version 5's kinds for a house's tasks 2 and 4 (1 and 3 carry something to another room), rotated over the houses so
# that every kind of the schema is drafted: v4 drafted near_original and moved_receptacle in every house, never
# other_carrier or closed_receptacle, and a look at the old place found the near_original object beside it in 10 of
# the 15 houses (the stale oracle's 20% SR)
V5_HOUSE_PAIRS = ((OC, CR), (NO, MR), (CR, OC), (MR, NO))
SET_ROOMS = (2, 3, 4, 6, 8)  # the house set's room counts (scenes/houses/house_<N>r_<S>.yaml, S = 0, 1, 2)


def house_kinds(name: str, n: int, version: int) -> list[str]:
    """The planned displacement kind of each of a house's ``n`` tasks: other_room for the odd tasks (t1, t3, ...);
    for the even ones version 4 takes v2's kinds in order (near_original, moved_receptacle), version 5 a pair of
    :data:`V5_HOUSE_PAIRS` chosen by the house's place in the set (house_<N>r_<S>: 3 x the room count's index + S,
    so the 15 houses use the pairs 4, 4, 4 and 3 times) or, for a house of another name, by its name's CRC-32."""
    if version < HOUSES_V5:
        return [OR if k % 2 == 0 else V2_KINDS[k % len(V2_KINDS)] for k in range(n)]
    m = re.fullmatch(r"house_(\d+)r_(\d+)", name)
    j = (3 * SET_ROOMS.index(int(m[1])) + int(m[2])) if m and int(m[1]) in SET_ROOMS else zlib.crc32(name.encode())
    pair = V5_HOUSE_PAIRS[j % len(V5_HOUSE_PAIRS)]
    return [OR if k % 2 == 0 else pair[(k // 2) % 2] for k in range(n)]


def draft_scene(scene: str, out: Path, *, seed: int = 0, n: int = 5, version: int = DYNA_V2,
                progress=print) -> list[Path]:
    """``hitmem tasks draft``: ``n`` tasks for ``scene`` (a name on the scene path, or a scene file) written to
    OUT/<scene>/ (``_common.yaml`` and ``<scene>_v3_t1..tn.yaml``; version 1: ``<scene>_t1..``), drawn from
    ``seed`` (same seed, same files). ``version``: the benchmark_version written, DYNA_V2 (3: Dyna v2's
    properties; 2 is the generalization set's), DYNA_HOUSES (4: v2's properties with the step budgets scaled
    with the floor, ``bench.protocol``, and the expert's path allowed to grow as much), HOUSES_V5 (5: version 4
    with :func:`house_kinds` rotating every kind into a house's tasks and every move but a moved receptacle's out
    of sight of the old place) or 1 (drafted as v1 was).
    Dyna v2 asks for 3-5 sub-goals, longer tasks, near_original to other furniture within 1.5 m, every picked
    target perceivable, and every other task's move out of sight of the old place; version 1 drafts as benchmark
    v1 did. Each task is composed, replayed and checked as ``hitmem validate`` checks it. Returns the files."""
    from ..errors import HitmemError

    if version not in (1, DYNA_V2, DYNA_HOUSES, HOUSES_V5):
        raise HitmemError(f"--version: {version} is not a Dyna version (1, {DYNA_V2} for Dyna v2, {HOUSES_V5} for "
                          f"the house set or {DYNA_HOUSES} for its first draft; 2 is the generalization set's)")
    env = DynaEnv(scene, render_rgb=False)
    info = SceneInfo(env, house_wide=version >= DYNA_HOUSES)
    name = env.scene.name
    steps_range = ROOM_STEPS if version < DYNA_V2 else V2_STEPS
    if version >= DYNA_HOUSES:  # the step limit grows with the floor (bench.protocol): so may the expert's path
        steps_range = (V2_STEPS[0], math.ceil(V2_STEPS[1] * scale_factor(env.scene)))
    rng = np.random.default_rng([seed, zlib.crc32(name.encode())])
    memory = {"objects": Counter(), "tasks": set()}
    drafters = [Drafter(info, rng, memory=memory, version=version),
                Drafter(info, rng, dupes=True, memory=memory, version=version)]
    folder = Path(out) / name
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "_common.yaml").write_text(
        f"# Shared fields of the {name} tasks (pulled in by each task with include:), drafted by\n"
        f"# hitmem tasks draft {name} --seed {seed} --n {n} --version {version}\n"
        f"benchmark_version: {version}\nscene: {name}\ncategory: {env.scene.spec.category}\n")
    kinds = house_kinds(name, n, version) if info.house else [V2_KINDS[k % len(V2_KINDS)] for k in range(n)]
    paths = []
    try:
        for k, kind in enumerate(kinds, start=1):
            trig = V2_TRIGGERS[(k - 1) % len(V2_TRIGGERS)]
            tid = f"{name}_t{k}" if version == 1 else f"{name}_v{version}_t{k}"  # unique beside v1's ids
            unseen = k % 2 == 1 or (version >= HOUSES_V5 and kind != MR)  # v5: all but a receptacle carried off
            accept = partial(v2_accept, out_of_sight=unseen) if version >= DYNA_V2 else None
            progress(f"... drafting {tid} ({kind} @ {trig})")
            try:
                data, draft, tries = draw_slot(env, info, drafters, tid, kind, trig, common=True, accept=accept,
                                               steps_range=steps_range)
            except RuntimeError as e:
                raise HitmemError(f"{scene}: {e} (tried every kind and trigger; a scene with more carriers and "
                                  "objects, or another --seed, may do)") from None
            path = folder / f"{tid}.yaml"
            path.write_text(dump_task(data, ["_common.yaml"]))
            verify(env, path, data)
            progress(f"{path}: {len(data['subgoals'])} sub-goals, {data['expert_steps']} expert steps, "
                     f"{tries} tries")
            paths.append(path)
    finally:
        env.close()
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", action="append", default=[],
                    help="a unit to (re)draft: a room scene, house_N, smoke_<category>, or 'smoke'; repeatable")
    ap.add_argument("--jobs", type=int, default=1, help="units drafted in parallel (results do not depend on it)")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every rejected candidate")
    args = ap.parse_args(argv)
    global VERBOSE
    VERBOSE = args.verbose
    todo = []
    for u in args.only or units():
        todo += [f"smoke_{c}" for c in SMOKE_SCENES] if u == "smoke" else [u]
    t0 = time.perf_counter()
    rows: list[Row] = []
    if args.jobs > 1 and len(todo) > 1:
        from multiprocessing import get_context

        with get_context("spawn").Pool(args.jobs) as pool:
            for unit, got in zip(todo, pool.map(run_unit, todo), strict=True):
                print(f"{unit}: {len(got)} tasks", flush=True)
                rows += got
    else:
        for unit in todo:
            t = time.perf_counter()
            got = run_unit(unit)
            print(f"{unit}: {len(got)} tasks in {time.perf_counter() - t:.1f} s", flush=True)
            rows += got
    print(summary(rows, time.perf_counter() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
