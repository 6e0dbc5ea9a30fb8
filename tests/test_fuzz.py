"""Property-based fuzzing of the input boundaries: scene files, task files and command-line arguments.

The property everywhere: bad input ends as one ``HitmemError`` line that names the file (or the flag) and the
field, exit code 2 at the command line; never another exception, never a traceback. Scene files are mutated from a
shipped scene and fuzzed heavily at the schema stage (cheap); only a few mutants are compiled (a MuJoCo compile
takes ~0.2 s). Task files are mutated from a shipped task with its ``include:`` copied alongside. The command
line is fuzzed with a recorder in place of the runner, so no episode runs and a valid combination can be checked
to reach the runner with the options it spelled. Examples are derandomized, so CI sees the same cases every time.
Each ``test_regression_*`` is a case the fuzzing found crashing, kept as a plain test.
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import functools
import io
import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from hitmem_cli.bench import runner
from hitmem_cli.bench.spec import TASK_ROOT, TaskError, check_against_scene, load_task_file
from hitmem_cli.cli import main
from hitmem_cli.errors import HitmemError
from hitmem_cli.sim import scene as scene_mod
from hitmem_cli.sim.scene import build_scene
from hitmem_cli.sim.spec import SCENE_ROOT, SceneError, load_scene_file
from hitmem_cli.vocabulary import CATEGORIES
from hitmem_cli.yamlio import YamlLoader

SCENE = SCENE_ROOT / "bathroom" / "bathroom_1.yaml"
TASK_DIR = TASK_ROOT / "dyna" / "kitchen_1"
TASK = TASK_DIR / "kitchen_1_t1.yaml"
TINY = Path(__file__).parent / "data" / "tiny_room.yaml"
REPORT_RUNS = Path(__file__).parent / "data" / "report_runs"


def fuzz(n: int):
    """Deterministic settings with ``n`` examples (function-scoped fixtures are reused on purpose: tmp dirs)."""
    return settings(max_examples=n, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                           HealthCheck.data_too_large])


def _load(path: Path):
    return yaml.load(path.read_text(), Loader=YamlLoader)


def _write(path: Path, data) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    return path


def assert_one_line(err: Exception, *paths: Path) -> None:
    """``err`` is a HitmemError of one line, ``<one of paths>: <field>: <problem>``."""
    assert isinstance(err, HitmemError), f"{type(err).__name__}: {err}"
    msg = str(err)
    assert len(msg.splitlines()) == 1, msg
    head = next((str(p) for p in paths if msg.startswith(f"{p}: ")), None)
    assert head is not None, f"does not start with {[str(p) for p in paths]}: {msg}"
    field, sep, problem = msg[len(head) + 2:].partition(": ")
    assert sep and field.strip() and problem.strip(), f"names no field: {msg}"


def _loads_or_fails_cleanly(stage: str, load, *paths: Path):
    """``load()``'s result, or None after checking that it failed with one clean line naming one of ``paths``;
    counts each outcome per ``stage`` (``pytest --hypothesis-show-statistics`` shows the mix)."""
    try:
        result = load()
    except Exception as e:  # noqa: BLE001 - the property: only HitmemError may leave, and one line of it
        assert_one_line(e, *paths)
        event(f"{stage}: rejected")
        return None
    event(f"{stage}: accepted")
    return result


# ---- mutations of a parsed YAML document ----------------------------------------------------------------------

WRONG = st.one_of(
    st.none(), st.booleans(), st.integers(-10**6, 10**6), st.sampled_from([-1, 0, 10**400, -10**400]),
    st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([1e308, -1e308, 1e-308, float("nan")]),
    st.text(max_size=12), st.sampled_from(["", "\n", "x\ny", "on", "in", "null", "é", "1e999", "kitchen_1"]),
    st.lists(st.one_of(st.floats(-5, 5), st.integers(-3, 3), st.text(max_size=3)), max_size=5),
    st.dictionaries(st.text(max_size=4), st.integers(), max_size=2),
)


def _nodes(node, prefix=()):
    """Every path (tuple of keys and indices) into ``node``, its own () first."""
    yield prefix
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        yield from _nodes(v, (*prefix, k))


def _at(doc, path):
    for k in path:
        doc = doc[k]
    return doc


@st.composite
def generic_edit(draw, doc):
    """Delete a key or item, replace a value with a wrong-typed one, or add an unknown key; in place."""
    path = draw(st.sampled_from(list(_nodes(doc))[1:]))
    parent, key = _at(doc, path[:-1]), path[-1]
    op = draw(st.sampled_from(["delete", "replace", "replace", "add_key"]))
    if op == "delete":
        del parent[key]
    elif op == "replace":
        parent[key] = draw(WRONG)
    elif isinstance(parent, dict):
        parent[draw(st.text(min_size=1, max_size=8))] = draw(WRONG)
    else:
        parent.insert(draw(st.integers(0, len(parent))), draw(WRONG))


def _mutant(draw, base, semantic_edits):
    doc = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 3))):
        edit = draw(st.sampled_from([generic_edit, *semantic_edits]))
        draw(edit(doc))
    return doc


# ---- scene files ---------------------------------------------------------------------------------------------

SCENE_BASE = _load(SCENE)
SCENE_IDS = [it["id"] for it in (*SCENE_BASE["furniture"], *SCENE_BASE["objects"])]
CATEGORY_NAMES = st.one_of(st.sampled_from(sorted(CATEGORIES)), st.sampled_from(["Bathtubb", "bathtub", "", "Sofa "]),
                           st.text(max_size=10))
ID_NAMES = st.one_of(st.sampled_from(SCENE_IDS), st.sampled_from(["nope_1", "", "Shelf_1", "1abc", "a b", "x\n"]),
                     st.text(max_size=8))
COORD = st.floats(-8, 12, allow_nan=False)


def _dicts(doc, *keys) -> list[dict]:
    """The mapping items of the lists ``doc[key]`` (earlier edits may have broken them)."""
    return [it for k in keys if isinstance(doc.get(k), list) for it in doc[k] if isinstance(it, dict)]


@st.composite
def scene_category(draw, doc):
    """Unknown category names, categories of the wrong role (a carried object under furniture), room types."""
    kind = draw(st.sampled_from(["furniture", "objects", "rooms"]))
    items = _dicts(doc, kind)
    if items:
        draw(st.sampled_from(items))["category" if kind != "rooms" else "type"] = draw(CATEGORY_NAMES)


@st.composite
def scene_ids(draw, doc):
    """Duplicate ids, ``on:`` / ``in:`` naming an unknown (or the wrong kind of) receptacle, furniture on itself."""
    items = _dicts(doc, "furniture", "objects")
    if items:
        it = draw(st.sampled_from(items))
        it[draw(st.sampled_from(["id", "on", "in", "surface"]))] = draw(ID_NAMES)


@st.composite
def scene_geometry(draw, doc):
    """Furniture moved (often outside the room), spawns moved, odd sizes, rooms and doors reshaped."""
    what = draw(st.sampled_from(["pos", "pos", "size_m", "spawn", "room", "door", "yaw"]))
    furniture = _dicts(doc, "furniture")
    if what == "pos" and furniture:
        draw(st.sampled_from(furniture))["pos"] = [draw(COORD), draw(COORD)]
    elif what == "size_m" and furniture:
        draw(st.sampled_from(furniture))["size_m"] = draw(st.lists(st.floats(-1, 12), min_size=2, max_size=4))
    elif what == "spawn":
        doc[draw(st.sampled_from(["ego_spawn", "human_spawn"]))] = [
            draw(COORD), draw(COORD), draw(st.sampled_from([0, 90, 180, 270, 45, -90, 1e300]))]
    elif what == "room" and _dicts(doc, "rooms"):
        _dicts(doc, "rooms")[0][draw(st.sampled_from(["min", "max"]))] = [draw(st.floats(-200, 200)),
                                                                          draw(st.floats(-200, 200))]
    elif what == "door":
        doc["doors"] = [{"at": [draw(COORD), draw(COORD)], "width_m": draw(st.floats(0, 4))}]
    elif furniture:
        draw(st.sampled_from(furniture))["yaw_deg"] = draw(st.sampled_from([0, 90, 45, 360, -90, 1.5]))


@st.composite
def scene_mutant(draw):
    return _mutant(draw, SCENE_BASE, [scene_category, scene_ids, scene_geometry])


@fuzz(300)
@given(doc=scene_mutant())
def test_mutated_scene_files_parse_or_fail_in_one_line(tmp_path, doc):
    path = _write(tmp_path / "bathroom_1.yaml", doc)
    _loads_or_fails_cleanly("parse", lambda: load_scene_file(path), path)


@st.composite
def geometric_mutant(draw):
    doc = copy.deepcopy(SCENE_BASE)
    for _ in range(draw(st.integers(1, 2))):
        draw(draw(st.sampled_from([scene_geometry, scene_geometry, scene_ids]))(doc))
    return doc


@fuzz(40)
@given(doc=geometric_mutant())
def test_mutated_scene_files_compile_or_fail_in_one_line(tmp_path, doc):
    """The geometry checks (footprints, walls, doors, spawns, reachability) and MuJoCo's compiler."""
    path = _write(tmp_path / "bathroom_1.yaml", doc)
    _loads_or_fails_cleanly("compile", lambda: build_scene(load_scene_file(path)), path)


SCENE_TEXT = SCENE.read_text()
RAW_FILES = st.one_of(
    st.binary(max_size=200),
    st.text(max_size=200).map(str.encode),
    st.tuples(st.integers(0, len(SCENE_TEXT)), st.text(max_size=5)).map(
        lambda t: (SCENE_TEXT[:t[0]] + t[1] + SCENE_TEXT[t[0]:]).encode()),
    st.integers(0, len(SCENE_TEXT)).map(lambda n: SCENE_TEXT[:n].encode()),
    st.sampled_from([b"", b"- a\n- b\n", b"42\n", b"null\n", b"[" * 3000, b"a: &x [*x]\n", b"\xef\xbb\xbfname: x\n",
                     b"name: a\x00b\n", b"!!python/object:os.system {}\n", b"\t- x\n"]),
)


@fuzz(150)
@given(raw=RAW_FILES)
def test_random_bytes_and_broken_yaml_fail_in_one_line(tmp_path, raw):
    path = tmp_path / "bathroom_1.yaml"
    path.write_bytes(raw)
    _loads_or_fails_cleanly("parse", lambda: load_scene_file(path), path)


@pytest.mark.parametrize("raw", [b"\xff\xfe\x00abc", b"[" * 3000, b"name: a\x00b\n"])
def test_regression_undecodable_deep_or_nul_yaml(tmp_path, raw):
    """Were UnicodeDecodeError, RecursionError, and a two-line ReaderError message."""
    path = tmp_path / "s.yaml"
    path.write_bytes(raw)
    with pytest.raises(HitmemError) as e:
        load_scene_file(path)
    assert_one_line(e.value, path)


@pytest.mark.parametrize(("edit", "field"), [
    (lambda d: d.__setitem__("ego_spawn", [1.0, 1.25, float("nan")]), "ego_spawn[2]"),
    (lambda d: d.__setitem__("ego_spawn", [float("inf"), 1.25, 0]), "ego_spawn[0]"),
    (lambda d: d["furniture"][0].__setitem__("pos", [float("nan"), 0.6]), "furniture[0].pos[0]"),
    (lambda d: d["objects"][1].__setitem__("yaw_deg", float("inf")), "objects[1].yaw_deg"),
    (lambda d: d["furniture"][5].__setitem__("size_m", [float("nan"), 0.6, 0.9]), "furniture[5].size_m[0]"),
    (lambda d: d["furniture"][5].__setitem__("size_m", [1e5, 0.6, 0.9]), "furniture[5].size_m"),  # was a hang
    (lambda d: d["rooms"][0].__setitem__("max", [1e300, 3]), "rooms[0].max[0]"),
    (lambda d: d["furniture"][0].__setitem__("id", "bathtub_1\n"), "furniture[0].id"),  # was accepted
    (lambda d: d["furniture"][0].__setitem__("category", "Bath\ntub"), "furniture[0].category"),
    (lambda d: d["furniture"][0].__setitem__("a\nb", 1), "furniture[0].a\\nb"),
])
def test_regression_non_finite_huge_and_multiline_scene_values(tmp_path, edit, field):
    """Were ValueError / OverflowError from int(nan) and numpy, a hang building a 100 km counter top, an id with a
    trailing newline accepted, and messages split over two lines by a quoted value."""
    doc = copy.deepcopy(SCENE_BASE)
    edit(doc)
    path = _write(tmp_path / "bathroom_1.yaml", doc)
    with pytest.raises(HitmemError) as e:
        build_scene(load_scene_file(path))
    assert_one_line(e.value, path)
    assert f": {field}: " in str(e.value), str(e.value)


def test_scene_and_task_errors_keep_quoted_line_breaks_as_escapes():
    """Any value quoted in a scene or task error (or MuJoCo's two-line compiler message) stays on one line."""
    for err in (SceneError("s.yaml: compile: Error: bad mesh\nElement name 'x'"), TaskError("t.yaml: id: 'a\r\nb'")):
        assert len(str(err).splitlines()) == 1 and "\\n" in str(err)


# ---- task files ----------------------------------------------------------------------------------------------

TASK_BASE = _load(TASK)
COMMON_BASE = _load(TASK_DIR / "_common.yaml")
KITCHEN_IDS = sorted({a[1] for block in TASK_BASE["expert"] for a in block} | set(TASK_BASE["targets"].values()))
OBJECT_IDS = st.one_of(st.sampled_from(KITCHEN_IDS), st.sampled_from(["nope_1", "bathtub_1", "", "Pan_1"]),
                       st.text(max_size=8))


@st.composite
def task_subgoals(draw, doc):
    """Broken sub-goals: unknown verbs and categories, wrong arity, empty."""
    sgs = doc.get("subgoals")
    if isinstance(sgs, list) and sgs:
        i = draw(st.integers(0, len(sgs) - 1))
        verb = draw(st.sampled_from(["Pick", "Put", "Open", "Close", "Throw", "pick", ""]))
        sgs[i] = [verb, *draw(st.lists(CATEGORY_NAMES, max_size=3))]


@st.composite
def task_targets(draw, doc):
    """Targets, goals, agent and expert actions naming objects absent from the scene (or of another category)."""
    where = draw(st.sampled_from(["targets", "goal", "agent", "expert"]))
    try:
        if where == "targets":
            doc["targets"][draw(st.sampled_from(sorted(doc["targets"])))] = draw(OBJECT_IDS)
        elif where == "goal":
            doc["goal"][0][draw(st.sampled_from(["object", "on", "in", "open", "held"]))] = draw(OBJECT_IDS)
        elif where == "agent":
            doc["external_agent"][0]["actions"][0][1] = draw(OBJECT_IDS)
        else:
            doc["expert"][0][0] = [draw(st.sampled_from(["GoToObject", "LookUp", "Fly"])), draw(OBJECT_IDS)]
    except (KeyError, IndexError, TypeError):  # an earlier edit removed what this one edits
        pass


@st.composite
def task_triggers(draw, doc):
    """Triggers with negative, zero, huge or several conditions; displacement kinds unknown."""
    agents = doc.get("external_agent")
    if isinstance(agents, list) and agents and isinstance(agents[0], dict):
        steps = st.one_of(st.integers(-5, 10), st.sampled_from([10**12, -10**12]), WRONG)
        agents[0]["trigger"] = draw(st.dictionaries(st.sampled_from(["before_start", "after_subgoal", "at_step",
                                                                     "after"]), steps, max_size=2))
        if draw(st.booleans()):
            agents[0]["kind"] = draw(st.sampled_from(["other_room", "teleport", ""]))


@st.composite
def task_levels(draw, doc):
    """Instruction levels renamed, missing, empty or too short; poses off the grid."""
    inst = doc.get("instructions")
    if draw(st.booleans()) and isinstance(inst, dict) and inst:
        key = draw(st.sampled_from(sorted(inst)))
        value = inst.pop(key)
        if draw(st.booleans()):
            inst[draw(st.sampled_from(["clearr", "hard", "Clear", key]))] = draw(st.sampled_from([value, "", "hi"]))
    else:
        doc[draw(st.sampled_from(["ego", "human"]))] = {
            "position": [draw(COORD), draw(COORD)], "heading_deg": draw(st.sampled_from([0, 90, 45, -90]))}


INCLUDES = st.sampled_from([["_common.yaml"], ["_missing.yaml"], "_common.yaml", ["kitchen_1_t1.yaml"], [1], {"a": 1},
                            ["../../nowhere/_x.yaml"], [], ["_common.yaml", "_common.yaml"], None])
COMMON_INCLUDES = st.sampled_from([None, None, None, ["kitchen_1_t1.yaml"], ["_common.yaml"], ["_nope.yaml"]])


@st.composite
def task_case(draw):
    """(task document, _common.yaml document): mutated, with their includes (a missing one, a cycle, ...)."""
    doc = _mutant(draw, TASK_BASE, [task_subgoals, task_targets, task_triggers, task_levels])
    if draw(st.integers(0, 4)) == 0:
        doc["include"] = draw(INCLUDES)
    common = copy.deepcopy(COMMON_BASE)
    inc = draw(COMMON_INCLUDES)
    if inc is not None:
        common["include"] = inc
    if draw(st.integers(0, 4)) == 0:
        draw(generic_edit(common))
    return doc, common


@functools.cache
def _kitchen():
    return scene_mod.load_scene("kitchen_1")


@fuzz(250)
@given(case=task_case())
def test_mutated_task_files_load_or_fail_in_one_line(tmp_path, case):
    """load_task_file (includes, schema, self-consistency), then check_against_scene on the compiled kitchen_1."""
    doc, common = case
    folder = tmp_path / "kitchen_1"
    shutil.rmtree(folder, ignore_errors=True)
    path = _write(folder / "kitchen_1_t1.yaml", doc)
    _write(folder / "_common.yaml", common)
    files = (path, (folder / "_common.yaml").resolve(), path.resolve())
    task = _loads_or_fails_cleanly("load", lambda: load_task_file(path), *files)
    if task is not None and task.scene == "kitchen_1":
        _loads_or_fails_cleanly("scene check", lambda: check_against_scene(task, _kitchen()), *files)


@st.composite
def task_scene_case(draw):
    """A schema-valid task whose ids, placements or poses may not fit the scene (one or two such edits)."""
    doc = copy.deepcopy(TASK_BASE)
    for _ in range(draw(st.integers(1, 2))):
        draw(draw(st.sampled_from([task_targets, task_targets, task_levels]))(doc))
    return doc


@fuzz(120)
@given(doc=task_scene_case())
def test_tasks_that_do_not_fit_the_scene_fail_in_one_line(tmp_path, doc):
    folder = tmp_path / "kitchen_1"
    path = _write(folder / "kitchen_1_t1.yaml", doc)
    _write(folder / "_common.yaml", COMMON_BASE)
    task = _loads_or_fails_cleanly("load", lambda: load_task_file(path), path)
    if task is not None:
        _loads_or_fails_cleanly("scene check", lambda: check_against_scene(task, _kitchen()), path)


@pytest.mark.parametrize(("edit", "field"), [
    (lambda d: d.__setitem__("ego", {"position": [float("inf"), 2.25]}), "ego.position[0]"),
    (lambda d: d.__setitem__("id", "kitchen_1_t1\n"), "id"),  # was accepted by the id pattern
    (lambda d: d["targets"].__setitem__("Pan", "pan\n1"), "targets.Pan"),
])
def test_regression_task_values(tmp_path, edit, field):
    """Were an OverflowError from the grid lookup, an id with a trailing newline passing the id pattern, and
    two-line messages."""
    doc = copy.deepcopy(TASK_BASE)
    edit(doc)
    folder = tmp_path / "kitchen_1"
    path = _write(folder / "kitchen_1_t1.yaml", doc)
    _write(folder / "_common.yaml", COMMON_BASE)
    with pytest.raises(HitmemError) as e:
        check_against_scene(load_task_file(path), _kitchen())
    assert_one_line(e.value, path)
    assert f": {field}: " in str(e.value), str(e.value)


# ---- the command line ----------------------------------------------------------------------------------------


def _cli(argv: list[str]) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of ``hitmem argv`` in-process; any exception other than SystemExit escapes."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            main(argv)
            code = 0
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else 1
    return code, out.getvalue(), err.getvalue()


def assert_clean_exit(code: int, err: str) -> None:
    """Exit 0, 1 or 2; on 2 one ``error: ...`` line or click's usage error; never a traceback."""
    assert code in (0, 1, 2), (code, err)
    assert "Traceback" not in err, err
    if code == 2:
        usage = err.startswith("Usage: ") and "Error" in err
        assert usage or (err.startswith("error: ") and len(err.strip().splitlines()) == 1), err


def _fuzz_cli(argv: list[str]) -> tuple[int, str, str]:
    """``_cli`` inside a property test: checks the exit and counts the exit codes for the statistics."""
    code, out, err = _cli(argv)
    assert_clean_exit(code, err)
    event(f"exit {code}")
    return code, out, err


class Recorder:
    """Stands in for ``runner.run``: records each call, runs nothing."""

    def __init__(self):
        self.calls: list[dict] = []

    def __call__(self, method, tasks, out, **kw):
        self.calls.append({"method": method, "tasks": [t.id for t in tasks], "out": Path(out), **kw})
        return [], "| table |\n"


@pytest.fixture()
def recorder(monkeypatch, tmp_path):
    rec = Recorder()
    monkeypatch.setattr(runner, "run", rec)
    monkeypatch.setattr(scene_mod, "load_scene", functools.cache(scene_mod.load_scene))
    monkeypatch.setenv("HITMEM_CACHE_DIR", str(tmp_path / "cache"))
    # --planner llm is checked before any episode: an endpoint and a model make it valid (nothing is sent)
    monkeypatch.setenv("HITMEM_LLM_BASE_URL", "http://127.0.0.1:9/v1")
    monkeypatch.setenv("HITMEM_LLM_MODEL", "test-model")
    return rec


@dataclasses.dataclass(frozen=True)
class Choice:
    """The values of one argument, valid and invalid."""

    valid: st.SearchStrategy
    invalid: st.SearchStrategy

    def draw(self, draw, broken: bool) -> tuple[str, bool]:
        """(value, is_valid): valid unless ``broken``, then either kind (so half the command lines are all valid)."""
        if broken and draw(st.booleans()):
            return draw(self.invalid), False
        return draw(self.valid), True


def opt(valid, invalid) -> Choice:
    return Choice(valid, invalid)


def ints(lo: int):
    return opt(st.one_of(st.integers(lo, 50), st.just(10**20)).map(str),
               st.one_of(st.integers(-10**6, lo - 1).map(str), st.sampled_from(["x", "1.5", "", "1e3"])))


RUN_OPTIONS = {
    "--method": opt(st.sampled_from(["expert", "hitmem", "all"]),
                    st.sampled_from(["hitmen", "", "HITMEM", "nope.module:Cls", ":", "..x:Y", "a:", "hitmem:",
                                     "hitmem_cli.methods.hitmem:Nope"])),
    "--tasks": opt(st.sampled_from(["smoke_kitchen", "smoke_kitchen,smoke_bathroom", "smoke_k*", " smoke_kitchen "]),
                   st.sampled_from(["nope_task", "zzz*", "/nonexistent/folder", "", ",", "tasks/smoke/nope.yaml",
                                    "smoke_kitchen,nope"])),
    "--seeds": ints(1),
    "--workers": ints(0),
    "--instructions": opt(st.sampled_from(["clear", "medium", "vague", "all", "clear,vague"]),
                          st.sampled_from(["loud", "", "clear,,vague", "CLEAR", "all,clear"])),
    "--planner": opt(st.sampled_from(["rule", "oracle", "llm"]), st.sampled_from(["gpt", "", "Rule"])),
    "--noise": opt(st.sampled_from(["default", "none"]), st.sampled_from(["loud", "", "None"])),
}
SETS = {"lambda_base=0.0": ("lambda_base", 0.0), "hierarchy=false": ("hierarchy", False),
        "theta_sem=0.75": ("theta_sem", 0.75), "confusion_p=0.1": ("confusion_p", 0.1)}
BAD_SETS = ["=1", "a", "a==b", "nope=1", " =3", "confusion_p=abc", "confusion_p=[1]", "lambda_base=abc",
            "hierarchy=2", "top_k=1.5"]


@st.composite
def run_args(draw):
    """(argv, spelled options, all valid?) for ``hitmem run``."""
    broken = draw(st.booleans())
    chosen = {k: v.draw(draw, broken) for k, v in RUN_OPTIONS.items() if draw(st.booleans())}
    method = chosen.get("--method", ("expert", True))[0]
    sets = []
    if method in ("hitmem", "expert") and draw(st.booleans()):
        pair = opt(st.sampled_from(sorted(SETS)), st.sampled_from(BAD_SETS))
        sets = [pair.draw(draw, broken) for _ in range(draw(st.integers(1, 3)))]
    valid = all(ok for _, ok in chosen.values()) and all(ok for _, ok in sets) and not (sets and method == "expert")
    argv = ["run"] + [x for k, (v, _) in chosen.items() for x in (k, v)] + [x for s, _ in sets for x in ("--set", s)]
    return argv, {k: v for k, (v, _) in chosen.items()}, [s for s, _ in sets], valid


@fuzz(150)
@given(case=run_args())
def test_run_arguments_fail_cleanly_or_reach_the_runner_as_spelled(recorder, tmp_path, case):
    argv, spelled, sets, valid = case
    recorder.calls.clear()
    code, _, err = _fuzz_cli([*argv, "--out", str(tmp_path / "out")])
    assert code == (0 if valid else 2), (argv, err)
    if not valid:
        assert not recorder.calls
        return
    method = spelled.get("--method", "expert")
    from hitmem_cli.bench.methods import MEMORY_METHODS

    methods = sorted(MEMORY_METHODS) if method == "all" else [method]
    assert sorted(c["method"] for c in recorder.calls) == methods
    levels = {"all": ["clear", "medium", "vague"]}.get(spelled.get("--instructions", "clear"),
                                                      spelled.get("--instructions", "clear").split(","))
    for c in recorder.calls:
        assert c["seeds"] == int(spelled.get("--seeds", 1))
        assert "--workers" not in spelled or c["workers"] == int(spelled["--workers"])
        assert list(c["levels"]) == levels
        assert c["options"]["planner"] == spelled.get("--planner", "rule")
        assert c["options"]["noise"] == spelled.get("--noise", "default")
        assert c["options"]["params"] == dict(SETS[s] for s in sets)
        assert c["tasks"] and all(t.startswith("smoke_") for t in c["tasks"])
        assert c["out"] == tmp_path / "out" / (c["method"] if method == "all" else "")


# where --out, --cache-dir and HITMEM_CACHE_DIR may point: (kind, valid); made under the test's tmp folder
WRITE_PLACES = {"new folder": True, "missing parents": True, "existing folder": True, "existing file": False,
          "under a file": False, "under /proc": False, "read-only folder": False}
ENV_VALUES = {"MUJOCO_GL": (["egl", "osmesa", " EGL "], ["nonsense", "disable", "egl2"]),
              "HITMEM_CACHE_MAX_GB": (["0", "4", "0.5"], ["lots", "-1", "nan", "inf", ""]),
              "HITMEM_LLM_BASE_URL": (["http://127.0.0.1:9/v1", "https://x.example/v1"],
                                      ["localhost:8000", "ftp://x", "http://"])}


def _place(tmp_path: Path, kind: str, stack: contextlib.ExitStack) -> Path:
    afile = tmp_path / "a_file"
    afile.write_text("x")
    if kind == "read-only folder":
        ro = tmp_path / "ro"
        ro.mkdir(exist_ok=True)
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs", str(ro)], capture_output=True)
        if r.returncode != 0:  # not root: the permission bits do (root ignores them, so it mounts)
            ro.chmod(0o555)
            stack.callback(ro.chmod, 0o755)
        else:
            stack.callback(subprocess.run, ["umount", "-l", str(ro)], capture_output=True)
        return ro / "x"
    return {"new folder": tmp_path / "new", "missing parents": tmp_path / "a" / "b" / "c",
            "existing folder": tmp_path, "existing file": afile, "under a file": afile / "x",
            "under /proc": Path("/proc/hitmem_fuzz")}[kind]


@fuzz(60)
@given(data=st.data())
def test_run_paths_and_environment_fail_first_or_reach_the_runner(recorder, tmp_path, data):
    """Every --out, --cache-dir, HITMEM_CACHE_DIR and environment value: exit 0 with the run reaching the runner
    when all are usable, else one line and exit 2 before the runner."""
    recorder.calls.clear()
    where = tmp_path / f"case{len(list(tmp_path.iterdir()))}"
    where.mkdir()
    valid = True
    before = os.environ.get("HITMEM_CACHE_DIR")  # --cache-dir sets it in this process
    with contextlib.ExitStack() as stack, pytest.MonkeyPatch.context() as monkeypatch:
        stack.callback(os.environ.__setitem__, "HITMEM_CACHE_DIR", before)
        out_kind = data.draw(st.sampled_from(sorted(WRITE_PLACES)), label="--out")
        argv = ["run", "--tasks", "smoke_kitchen", "--out", str(_place(where, out_kind, stack))]
        valid &= WRITE_PLACES[out_kind]
        for flag in ("--cache-dir", "HITMEM_CACHE_DIR"):
            if data.draw(st.booleans(), label=f"with {flag}"):
                kind = data.draw(st.sampled_from(sorted(WRITE_PLACES)), label=flag)
                place = str(_place(where, kind, stack))
                valid &= WRITE_PLACES[kind]
                if flag == "--cache-dir":
                    argv += ["--cache-dir", place]
                else:
                    monkeypatch.setenv(flag, place)
        for var, (good, bad) in ENV_VALUES.items():
            if data.draw(st.booleans(), label=f"with {var}"):
                ok = data.draw(st.booleans(), label=f"{var} valid")
                monkeypatch.setenv(var, data.draw(st.sampled_from(good if ok else bad), label=var))
                valid &= ok
        code, _, err = _fuzz_cli(argv)
    assert code == (0 if valid else 2), (argv, err)
    assert bool(recorder.calls) == valid, (argv, err)


def test_regression_bad_method_paths_and_noise_values(recorder, tmp_path):
    """Were a ValueError (empty module name), a TypeError (relative import) and a ValueError from float('abc')
    with a traceback; an unknown --noise reached the runner."""
    for argv in (["--method", ":"], ["--method", "..x:Y"], ["--method", "hitmem", "--set", "confusion_p=abc"],
                 ["--noise", "loud"], ["--method", "hitmem", "--set", "confusion_p=[1]"],
                 ["--method", "hitmem", "--set", "lambda_base=abc"]):  # was an error inside every episode
        code, _, err = _cli(["run", "--tasks", "smoke_kitchen", "--out", str(tmp_path), *argv])
        assert code == 2 and err.startswith("error: ") and len(err.strip().splitlines()) == 1, (argv, err)
    assert not recorder.calls


SUITE_NAMES = opt(st.sampled_from(["components", "tracking"]),
                  st.sampled_from(["nope", "", "suites/nope.yaml", "components ", "../components"]))


@fuzz(30)
@given(data=st.data(), broken=st.booleans())
def test_ablate_arguments_fail_cleanly_or_reach_the_runner(recorder, tmp_path, data, broken):
    suite, tasks, seeds, workers = (c.draw(data.draw, broken) for c in (SUITE_NAMES, RUN_OPTIONS["--tasks"], ints(1),
                                                                          ints(0)))
    recorder.calls.clear()
    argv = ["ablate", suite[0], "--tasks", tasks[0], "--seeds", seeds[0], "--workers", workers[0],
            "--out", str(tmp_path / "ablate")]
    code, _, err = _fuzz_cli(argv)
    valid = suite[1] and tasks[1] and seeds[1] and workers[1]
    assert code == (0 if valid else 2), (argv, err)
    assert bool(recorder.calls) == valid


def test_regression_ablate_name_with_a_line_break_and_empty_tasks(recorder, tmp_path):
    """Were a two-line error (the suite name quoted as given), and an empty --tasks silently meaning the suite's."""
    for argv in (["no\nsuch"], ["components", "--tasks", ""]):
        code, _, err = _cli(["ablate", *argv, "--out", str(tmp_path)])
        assert code == 2 and err.startswith("error: ") and len(err.strip().splitlines()) == 1, (argv, err)
    assert not recorder.calls


@fuzz(30)
@given(raw=st.one_of(st.binary(max_size=60), st.sampled_from([b"name: x\nvariants: []\n", b"- 1\n",
                                                               b"name: x\nvariants: [{name: a}, {name: A}]\n",
                                                               b"name: x\nvariants: [{name: a, planner: 3}]\n"])))
def test_ablate_with_a_broken_suite_file_fails_in_one_line(recorder, tmp_path, raw):
    path = tmp_path / "mine.yaml"
    path.write_bytes(raw)
    code, _, err = _fuzz_cli(["ablate", str(path), "--tasks", "smoke_kitchen", "--out", str(tmp_path / "o")])
    assert code == 2 and str(path) in err and not recorder.calls


ROW_LINES = st.sampled_from([
    (REPORT_RUNS / "hitmem" / "episodes.jsonl").read_text().splitlines()[0], "{}", "[1]", "not json", "",
    '{"method": 1}', '{"method": "m", "task": "t", "seed": 0, "instruction_level": "clear"}', "null", '"row"',
])


@st.composite
def report_dirs(draw, root: Path):
    """Folders for ``hitmem report``: a real run, an empty folder, a missing one, one with broken rows or a
    broken suite.json."""
    dirs = []
    for k in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["run", "empty", "missing", "rows", "suite"]))
        d = root / f"d{k}_{kind}"
        if kind == "run":
            shutil.copytree(REPORT_RUNS / "hitmem", d / "hitmem")
        elif kind == "empty":
            d.mkdir(parents=True)
        elif kind == "rows":
            (d / "m").mkdir(parents=True)
            (d / "m" / "episodes.jsonl").write_text("".join(x + "\n" for x in draw(st.lists(ROW_LINES, min_size=1,
                                                                                          max_size=3))))
        elif kind == "suite":
            d.mkdir(parents=True)
            (d / "suite.json").write_text(draw(st.sampled_from(["{}", "[]", "not json", '{"variants": [{}]}'])))
        dirs.append(str(d))
    return dirs


FORMATS = opt(st.sampled_from(["md", "md,csv", "tex", "md,,csv"]), st.sampled_from(["pdf", "md,x", "MD"]))


@fuzz(40)
@given(data=st.data(), broken=st.booleans())
def test_report_arguments_and_broken_runs_fail_cleanly(tmp_path, data, broken):
    fmt = FORMATS.draw(data.draw, broken)
    root = tmp_path / f"r{len(list(tmp_path.iterdir()))}"
    dirs = data.draw(report_dirs(root))
    code, _, err = _fuzz_cli(["report", *dirs, "--out", str(root / "report"), "--format", fmt[0]])
    if not fmt[1] or any(d.endswith("_missing") for d in dirs):
        assert code == 2, err


@pytest.mark.parametrize(("name", "text"), [
    ("episodes.jsonl", "{}\n"), ("episodes.jsonl", "[1]\n"), ("episodes.jsonl", '{"method": 1}\n'),
    ("suite.json", "not json"), ("suite.json", "{}"), ("suite.json", '{"variants": [{}]}'),
])
def test_regression_report_on_broken_rows_and_suite_records(tmp_path, name, text):
    """Were KeyError, TypeError and JSONDecodeError tracebacks out of the report."""
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / name).write_text(text)
    code, _, err = _cli(["report", str(tmp_path / "run"), "--out", str(tmp_path / "rep")])
    assert code == 2 and err.startswith(f"error: {tmp_path / 'run' / name}: "), err
    assert len(err.strip().splitlines()) == 1, err


@fuzz(60)
@given(selector=st.one_of(st.sampled_from(["dyna", "smoke", "houses", "all", "smoke_*", "kitchen_1_t1,smoke_kitchen",
                                           "nope", "", ",", "*", "[", "tests/data/tasks", "/nonexistent",
                                           "tests/data/tiny_room.yaml", "README.md"]),
                          st.text(max_size=12)),
       as_json=st.booleans())
def test_tasks_list_selectors(selector, as_json):
    code, out, err = _fuzz_cli(["tasks", "list", selector, *(["--json"] if as_json else [])])
    if code == 0 and as_json:
        assert all(json.loads(line)["id"] for line in out.splitlines())


POSES = opt(st.sampled_from(["0.5,0.5,0", "0.5,0.5,90,30", "1.0,0.5,180"]),
            st.sampled_from(["1,1,45", "a,b,c", "1,2", "", "nan,nan,0", "1,inf,0", "inf,0,0", "1e308,0,0",
                             "0.5,0.5,0,0,0", "2,1.5,0", "0.5,0.5,0,45"]))
RANDOM_POSES = st.tuples(COORD, COORD, st.sampled_from([0, 90, 7])).map(lambda t: f"{t[0]},{t[1]},{t[2]}")
SCENES = opt(st.just(str(TINY)), st.sampled_from(["kitchen_9", "", "nope.yaml", "/nonexistent/s.yaml", "README.md"]))
SIZES = opt(st.sampled_from(["1", "32", "48"]), st.sampled_from(["0", "-5", "x", "100000", "401"]))


@fuzz(40)
@given(data=st.data(), broken=st.booleans())
def test_scenes_render_arguments(tmp_path, data, broken):
    scene, pose, size = (c.draw(data.draw, broken) for c in (SCENES, POSES, SIZES))
    if data.draw(st.integers(0, 3)) == 0:  # a random pose: valid or not, it must fail cleanly if at all
        pose = (data.draw(RANDOM_POSES), None)
    out = tmp_path / f"o{len(list(tmp_path.iterdir()))}"
    code, _, err = _fuzz_cli(["scenes", "render", scene[0], "--pose", pose[0], "--size", size[0], "--out", str(out)])
    oks = (scene[1], pose[1], size[1])
    if False in oks or None not in oks:
        assert code == (2 if False in oks else 0), err
    if code == 0:
        assert all((out / f"{n}.png").exists() for n in ("rgb", "depth", "seg"))


def test_regression_render_pose_with_infinity_and_huge_size(tmp_path):
    """Was an OverflowError from the grid lookup; a huge --size tried to allocate the image."""
    for argv in (["--pose", "1,inf,0"], ["--pose", "inf,0,0"], ["--size", "100000"], ["--size", "0"]):
        code, _, err = _cli(["scenes", "render", str(TINY), "--out", str(tmp_path), *argv])
        assert code == 2 and "Traceback" not in err, (argv, err)
    assert not any(tmp_path.iterdir())


def test_property_helpers_reject_what_they_should():
    """The checks above can fail: a two-line message, a missing path or field, a non-HitmemError."""
    p = Path("/x/s.yaml")
    for err in (HitmemError(f"{p}: a\nb: c"), HitmemError("s.yaml: rooms: bad"), HitmemError(f"{p}: no field"),
                KeyError("rooms")):
        with pytest.raises(AssertionError):
            assert_one_line(err, p)
    assert_one_line(HitmemError(f"{p}: rooms[0].min: bad"), p)
    for code, err in ((3, ""), (2, "Traceback (most recent call last):\n"), (2, "error: a\nb\n")):
        with pytest.raises(AssertionError):
            assert_clean_exit(code, err)


# ---- the LLM planner's reading of an answer ------------------------------------------------------------------

VERB_WORDS = st.sampled_from(["Pick", "Put", "Open", "Close", "pick", "PUT", "Throw", "", "<Pick"])
CATEGORY_WORDS = st.sampled_from(["Apple", "Book", "Fridge", "Sofa", "dining table", "refrigerator", "Bok", "Apple ",
                                  "Box", "Drawer"])
JSON_LEAVES = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(), st.text(max_size=8), VERB_WORDS,
                        CATEGORY_WORDS)
JSON_KEYS = st.one_of(st.sampled_from(["subgoals", "sub_goals", "plan", "steps", "verb", "action", "object", "obj",
                                       "receptacle", "target", "destination"]), st.text(max_size=5))
JSON_VALUES = st.recursive(JSON_LEAVES, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                                st.dictionaries(JSON_KEYS, inner, max_size=4)),
                           max_leaves=16)
SUBGOAL_ITEMS = st.one_of(
    st.lists(st.one_of(VERB_WORDS, CATEGORY_WORDS, JSON_LEAVES), max_size=4),
    st.tuples(VERB_WORDS, st.lists(CATEGORY_WORDS, max_size=3)).map(lambda t: f"<{t[0]}, {', '.join(t[1])}>"),
    st.fixed_dictionaries({"verb": VERB_WORDS, "object": CATEGORY_WORDS}, optional={"receptacle": CATEGORY_WORDS}),
)
OBJECTS, PLACES = st.sampled_from(["Apple", "Book", "Box", "apple"]), st.sampled_from(["Sofa", "Fridge", "Box", "Bed"])
WELL_FORMED = st.lists(st.one_of(st.tuples(st.just("Pick"), OBJECTS), st.tuples(st.just("Put"), OBJECTS, PLACES),
                                 st.tuples(st.sampled_from(["Open", "Close"]), st.sampled_from(["Fridge", "Box"]))
                                 ).map(list), min_size=1, max_size=4)
PLANS = st.one_of(WELL_FORMED, st.lists(SUBGOAL_ITEMS, max_size=5)).flatmap(
    lambda items: st.sampled_from([items, {"subgoals": items}, {"plan": items}, {"steps": items, "x": 1}]))


@st.composite
def llm_answers(draw):
    """What a chat model might send back: plan-shaped or arbitrary JSON, in fences, amid text, cut off, or none."""
    text = json.dumps(draw(st.one_of(PLANS, PLANS, JSON_VALUES)))
    how = draw(st.sampled_from(["plain", "fenced", "chatty", "cut", "noise", "deep"]))
    if how == "fenced":
        return f"```json\n{text}\n```"
    if how == "chatty":
        return f"{draw(st.text(max_size=20))} {text} {draw(st.text(max_size=20))}"
    if how == "cut":
        return text[:draw(st.integers(0, len(text)))]
    if how == "noise":
        return draw(st.text(max_size=60))
    if how == "deep":
        return "[" * draw(st.integers(1, 5000)) + text
    return text


@fuzz(300)
@given(answer=llm_answers())
def test_llm_answer_parsing_gives_a_valid_plan_or_a_bad_reply(answer, monkeypatch):
    """parse_reply returns checked sub-goals or raises its _BadReply (never another exception); the planner around
    it returns a plan or raises one-line PlannerError."""
    from hitmem_cli.planning import llm
    from hitmem_cli.planning.types import ARITY, PlannerError

    try:
        plan = llm.parse_reply(answer)
    except llm._BadReply:
        event("parse: rejected")
        plan = None
    if plan is not None:
        event("parse: accepted")
        assert plan and all(sg.verb in ARITY and sg.obj in CATEGORIES for sg in plan)
        assert all((sg.receptacle in CATEGORIES) == (sg.verb == "Put") for sg in plan)
    planner = llm.LLMPlanner("http://127.0.0.1:9/v1", "test-model", retries=0, retry_delay_s=0)
    monkeypatch.setattr(planner, "_post", lambda messages: answer)
    try:
        assert planner.plan("Put the book on the sofa.").subgoals == plan
    except PlannerError as e:
        assert plan is None and len(str(e).splitlines()) == 1, str(e)


def test_regression_llm_answer_nested_too_deeply():
    """Was a RecursionError out of json's decoder."""
    from hitmem_cli.planning import llm

    with pytest.raises(llm._BadReply, match="nested too deeply"):
        llm.parse_reply("[" * 5000)
