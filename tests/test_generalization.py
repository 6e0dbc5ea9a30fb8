"""The generalization suite (paper Table 5): the scene generator, the committed generated scenes, their tasks (a
mid-task relocation of a later sub-goal's target to another valid receptacle), and the suite with one method per
variant, run and reported."""

from __future__ import annotations

import json

import pytest

from hitmem_cli.bench.spec import TASK_ROOT, load_task_file, resolve_tasks, task_files
from hitmem_cli.cli import main
from hitmem_cli.errors import HitmemError
from hitmem_cli.sim.generate import ROOM_SIZE_M, generate_scene, scene_yaml
from hitmem_cli.sim.spec import SCENE_ROOT, load_scene_file, parse_scene, scene_files
from hitmem_cli.vocabulary import CATEGORIES, can_place

GENERATED = sorted((SCENE_ROOT / "generated").glob("*.yaml"))
GEN_TASKS = task_files(TASK_ROOT / "generalization")
ROOMS = [load_scene_file(p) for n, p in scene_files().items() if not n.startswith(("gen_", "house_"))]
HAND_WRITTEN = [s for s in ROOMS if "hitmem scenes generate" not in s.description]  # Dyna v2's bathrooms are generated


def _carriers(data: dict) -> int:
    return sum(CATEGORIES[f["category"]].role == "carrier" for f in data["furniture"])


def test_generator_is_deterministic_and_seeds_and_categories_differ():
    a = generate_scene("bedroom", 7)
    assert a == generate_scene("bedroom", 7)
    b = generate_scene("bedroom", 8)
    assert b != a and b["furniture"] != a["furniture"]
    k = generate_scene("kitchen", 7)
    assert k["category"] == "kitchen" and {f["category"] for f in k["furniture"]} >= {"Fridge", "Sink", "StoveBurner"}
    assert "Bed" in {f["category"] for f in a["furniture"]} and "Bed" not in {f["category"] for f in k["furniture"]}
    for d in (a, b, k):
        spec = parse_scene(d, "<generated>")  # schema, ids, placement rules
        assert _carriers(d) >= 8 and len(spec.objects) >= 12
        assert d["rooms"][0]["max"][0] in ROOM_SIZE_M[d["category"]][0]


def test_generated_sizes_and_layouts_differ_from_the_hand_written_rooms():
    sizes = {tuple(s.rooms[0].max) for s in HAND_WRITTEN}
    layouts = {tuple(sorted((f.category, f.pos) for f in s.furniture)) for s in HAND_WRITTEN}
    assert len(HAND_WRITTEN) == 12 and len(sizes) == 12
    for p in GENERATED:
        s = load_scene_file(p)
        assert tuple(s.rooms[0].max) not in sizes, p
        assert tuple(sorted((f.category, f.pos) for f in s.furniture)) not in layouts, p


def test_committed_generated_scenes_meet_the_schema_and_counts_and_two_compile():
    from hitmem_cli.sim.scene import build_scene

    assert len(GENERATED) == 8
    assert sorted(load_scene_file(p).category for p in GENERATED) == sorted(
        ["kitchen", "living_room", "bedroom", "bathroom"] * 2)
    for p in GENERATED:
        s = load_scene_file(p)
        assert sum(CATEGORIES[f.category].role == "carrier" for f in s.furniture) >= 8, p
        assert len(s.objects) >= 12 and all(can_place(o.category, s.item(o.receptacle).category) for o in s.objects)
    for name in ("gen_kitchen_1", "gen_bathroom_2"):  # the files are the generator's output for their seed
        path = SCENE_ROOT / "generated" / f"{name}.yaml"
        category, seed = name[len("gen_"):].rsplit("_", 1)
        assert path.read_text() == scene_yaml(generate_scene(category, int(seed)))
        scene = build_scene(load_scene_file(path))
        assert len(scene.catalog.of_role("carrier")) >= 8 and len(scene.catalog.of_role("carried")) >= 12


def test_a_size_replaces_the_drawn_one_and_the_v2_bathrooms_are_the_generators_output():
    big = generate_scene("bathroom", 12, size=(4.75, 3.75))
    assert big["rooms"][0]["max"] == [4.75, 3.75] and "--size 4.75,3.75" in big["description"]
    assert generate_scene("bathroom", 12)["rooms"][0]["max"] != [4.75, 3.75]
    for name, seed in (("bathroom_4", 12), ("bathroom_5", 13), ("bathroom_6", 16)):
        data = generate_scene("bathroom", seed, name=name, size=(4.75, 3.75))
        data["description"] = data["description"].replace(
            "Generated bathroom", "Dyna v2 bathroom (the v1 bathrooms are too small for its 3-5 sub-goal tasks), "
            "generated")
        assert (SCENE_ROOT / "bathroom" / f"{name}.yaml").read_text() == scene_yaml(data)
    for size in ((1.0, 3.0), (4.1, 3.0), (4.0,), (9.0, 3.0)):
        with pytest.raises(HitmemError, match=r"^scenes generate: --size: "):
            generate_scene("bathroom", 1, size=size)


@pytest.mark.parametrize("category, seed, match", [
    ("kitchn", 1, r"^scenes generate: category: unknown room category 'kitchn'\. Did you mean: kitchen\?"),
    ("house", 1, "unknown room category 'house'"),
    ("kitchen", "1", r"--seed: must be a non-negative integer, got '1'"),
    ("kitchen", 1.5, "--seed: must be a non-negative integer, got 1.5"),
    ("kitchen", True, "--seed"),
    ("kitchen", -3, "--seed"),
])
def test_generator_rejects_bad_input_in_one_line(category, seed, match):
    with pytest.raises(HitmemError, match=match) as e:
        generate_scene(category, seed)
    assert "\n" not in str(e.value)


def test_scenes_generate_command_writes_a_valid_scene_named_after_the_file(tmp_path, capsys):
    out = tmp_path / "my_bathroom.yaml"
    with pytest.raises(SystemExit) as e:
        main(["scenes", "generate", "bathroom", "--seed", "3", "--out", str(out)])
    assert e.value.code == 0 and capsys.readouterr().out.strip() == str(out)
    spec = load_scene_file(out)
    assert spec.name == "my_bathroom" and spec.category == "bathroom"
    for argv in (["scenes", "generate", "garage", "--seed", "1", "--out", str(out)],
                 ["scenes", "generate", "bathroom", "--seed", "1", "--out", str(tmp_path / "x.txt")],
                 ["scenes", "generate", "bathroom", "--seed", "one", "--out", str(out)]):
        with pytest.raises(SystemExit) as e:
            main(argv)
        assert e.value.code == 2
    assert "error: --out: " in capsys.readouterr().err


@pytest.fixture(scope="module")
def gen_tasks():
    from hitmem_cli.bench.runner import load_tasks

    return load_tasks("generalization")  # loads every task and checks it against its compiled scene


def test_generalization_tasks_load_check_against_their_scenes_and_cover_every_generated_scene(gen_tasks):
    per_scene = {}
    for t in gen_tasks:
        per_scene[t.scene] = per_scene.get(t.scene, 0) + 1
    assert sorted(per_scene) == sorted(p.stem for p in GENERATED)
    assert set(per_scene.values()) <= {4, 5} and 32 <= len(gen_tasks) <= 40
    for t in gen_tasks:
        assert t.benchmark_version == 2 and 2 <= len(t.subgoals) <= 4, t.id
        assert len({t.instructions.clear, t.instructions.medium, t.instructions.vague}) == 3, t.id
        assert t.expert_steps and len(t.expert) == len(t.subgoals), t.id


def test_every_task_relocates_a_later_subgoals_target_mid_task_to_another_valid_receptacle(gen_tasks):
    scenes = {p.stem: load_scene_file(p) for p in GENERATED}
    kinds = set()
    for t in gen_tasks:
        scene = scenes[t.scene]
        assert len(t.external_agent) == 1, t.id
        d = t.external_agent[0]
        k = d.trigger.after_subgoal
        assert not d.trigger.before_start and k is not None and 1 <= k < len(t.subgoals), t.id
        ids = [[t.targets[c] for c in sg[1:]] for sg in t.subgoals]
        assert any(d.object in sg for sg in ids[k:]), t.id  # the ego still has to handle it
        assert not any(d.object in sg for sg in ids[:k]), t.id  # untouched so far: it is where the scene put it
        start = scene.item(d.object).receptacle
        dest = [oid for verb, oid in d.actions if verb == "PutObject"][-1]
        dest_info = CATEGORIES[scene.item(dest).category]
        assert dest != start and can_place(scene.item(d.object).category, dest_info.name), t.id
        assert d.kind in ("other_carrier", "closed_receptacle"), t.id
        assert dest_info.openable == (d.kind == "closed_receptacle"), t.id
        kinds.add(d.kind)
    assert kinds == {"other_carrier", "closed_receptacle"}


def test_generalization_selector_and_all_include_the_task_set():
    files = set(resolve_tasks("generalization"))
    assert files == set(GEN_TASKS.values()) and len(files) >= 32
    assert files <= set(resolve_tasks("all")) and set(resolve_tasks("dyna")) <= set(resolve_tasks("all"))
    assert load_task_file(GEN_TASKS["gen_bathroom_1_t1"]).scene == "gen_bathroom_1"


def test_generalization_suite_has_one_method_per_variant_and_rejects_a_bad_one(tmp_path):
    from hitmem_cli.bench.suites import load_suite

    suite = load_suite("generalization")
    assert suite.tasks == "generalization"
    assert [(v.name, v.method_of(suite)) for v in suite.variants] == [
        ("DovSG", "dovsg"), ("DynaMem", "dynamem"), ("HitMem", "hitmem")]
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nvariants:\n  - {name: a}\n  - {name: b, method: dynamen}\n")
    with pytest.raises(HitmemError, match=r"bad.yaml: variants\[1\]\.method: Unknown method 'dynamen'\. "
                                          r"Did you mean: dynamem\?") as e:
        load_suite(str(bad))
    assert "\n" not in str(e.value)
    bad.write_text("name: x\nmethod: hitmen\nvariants:\n  - {name: a}\n")
    with pytest.raises(HitmemError, match=r"bad.yaml: method: Unknown method 'hitmen'"):
        load_suite(str(bad))


def test_a_variant_runs_its_own_method(tmp_path):
    from hitmem_cli.bench.suites import load_suite, run_suite

    suite_file = tmp_path / "mini.yaml"
    suite_file.write_text("name: mini\nmethod: hitmem\ntasks: gen_bathroom_1_t3\nvariants:\n"
                          "  - {name: Expert, method: expert}\n")
    table = run_suite(load_suite(str(suite_file)), tmp_path / "abl", progress=lambda s: None)
    rows = [json.loads(x) for x in (tmp_path / "abl" / "mini" / "expert" / "episodes.jsonl").read_text().splitlines()]
    assert [(r["method"], r["success"]) for r in rows] == [("expert", True)]
    assert "| Expert | 100.00 | 100.00 | 100.00 | 100.00 | 1 |" in table


def test_report_renders_the_generalization_table_from_its_rows(tmp_path):
    from hitmem_cli.bench.suites import load_suite
    from hitmem_cli.report import report

    suite = load_suite("generalization")
    root = tmp_path / "abl" / suite.name
    root.mkdir(parents=True)
    (root / "suite.json").write_text(json.dumps({
        "suite": suite.model_dump(), "tasks": suite.tasks, "seeds": 1,
        "variants": [{"name": v.name, "folder": v.slug} for v in suite.variants]}))
    outcomes = {"dovsg": [(False, 0.0, 1), (True, 0.5, 2)], "dynamem": [(False, 0.0, 0), (False, 0.0, 1)],
                "hitmem": [(True, 1.0, 2), (True, 0.6, 2)]}
    for v in suite.variants:
        (root / v.slug).mkdir()
        rows = [{"task": f"t{i}", "seed": 0, "method": v.method, "instruction_level": "clear", "category": "kitchen",
                 "success": s, "spl": spl, "goal_met": met, "goal_total": 2}
                for i, (s, spl, met) in enumerate(outcomes[v.method])]
        (root / v.slug / "episodes.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    files = report([tmp_path / "abl"], tmp_path / "rep")
    text = (tmp_path / "rep" / "generalization.md").read_text()
    assert "| Variant | SR | SPL | GCR | SPL_exec | episodes |" in text
    assert "| DovSG | 50.00 | 25.00 | 75.00 | 25.00 | 2 |"  # no step counts: SPL_exec is SPL in text
    assert "| DynaMem | 0.00 | 0.00 | 25.00 | 0.00 | 2 |" in text
    assert "| HitMem | 100.00 | 80.00 | 100.00 | 80.00 | 2 |" in text
    assert {"generalization.md", "generalization.csv", "generalization.tex", "generalization.png"} <= {
        p.name for p in files}
