"""Task files: schema, include inheritance, checks against the scene, bad input, the expert, metrics, `run`."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from hitmem_cli.bench.metrics import aggregate
from hitmem_cli.bench.spec import TaskError, load_task_file
from hitmem_cli.cli import main
from hitmem_cli.yamlio import YamlLoader

TASKS = Path(__file__).parent / "data" / "tasks"
BREAD = TASKS / "kitchen_1_bread.yaml"


def _cli(capsys, *argv):
    with pytest.raises(SystemExit) as e:
        main(list(argv))
    out = capsys.readouterr()
    return e.value.code, out.out, out.err.strip()


def _variant(tmp_path, edit, name="kitchen_1_bread"):
    data = yaml.load(BREAD.read_text(), Loader=YamlLoader)
    data["include"] = [str(TASKS / "_kitchen_1.yaml")]
    edit(data)
    p = tmp_path / f"{name}.yaml"
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


def test_include_supplies_the_shared_fields():
    t = load_task_file(BREAD)
    assert (t.scene, t.category, t.benchmark_version) == ("kitchen_1", "kitchen", 1)
    assert t.subgoals == [["Pick", "Bread"], ["Put", "Bread", "DiningTable"]]


def test_the_file_overrides_what_it_includes(tmp_path):
    frag = tmp_path / "_base.yaml"
    frag.write_text("benchmark_version: 1\nscene: kitchen_2\ncategory: kitchen\nnotes: from the fragment\n")
    data = yaml.load(BREAD.read_text(), Loader=YamlLoader)
    data["include"] = ["_base.yaml"]
    data["scene"] = "kitchen_1"
    p = tmp_path / "kitchen_1_bread.yaml"
    p.write_text(yaml.safe_dump(data))
    t = load_task_file(p)
    assert t.scene == "kitchen_1" and t.notes == "from the fragment"


def test_schema_is_json_schema(capsys):
    code, out, _ = _cli(capsys, "tasks", "schema")
    schema = json.loads(out)
    assert code == 0 and "subgoals" in schema["properties"] and "include" in schema["properties"]


def _human_puts_into(data, receptacle):
    burst = data["external_agent"][0]
    burst["actions"] = burst["actions"][:2] + [["GoToObject", receptacle], ["PutObject", receptacle]]


@pytest.mark.parametrize("edit, field, words", [
    (lambda d: d.update(scene="kitchen_9"), "scene", "unknown scene"),
    (lambda d: d["targets"].update(Bread="bread_9"), "targets.Bread", "no object 'bread_9'"),
    (lambda d: d["targets"].update(Bread="knife_1"), "targets.Bread", "is a Knife"),
    (lambda d: d["goal"].__setitem__(0, {"object": "bread_1", "in": "coffeemachine_1"}), "goal[0]",
     "cannot be placed"),
    (lambda d: d["goal"].__setitem__(0, {"object": "bread_1", "on": "Toilet"}), "goal[0].on",
     "no Toilet in scene kitchen_1"),
    (lambda d: d["goal"].__setitem__(0, {"object": "bread_1", "in": "CoffeeMachine"}), "goal[0]",
     "cannot be placed in CoffeeMachine"),
    (lambda d: d.update(ego={"position": [2.0, 1.5], "heading_deg": 0}), "ego.position", "not a free grid point"),
    (lambda d: d["goal"].__setitem__(0, {"object": "bread_1", "on": "countertop_3"}), "expert",
     "does not reach the goal"),
    (lambda d: d.update(expert_steps=5), "expert_steps", "takes 16"),
    (lambda d: d["subgoals"].__setitem__(0, ["Grab", "Bread"]), "subgoals[0]", "verb must be one of"),
    (lambda d: d["subgoals"].__setitem__(0, ["Pick", "Breadd"]), "subgoals[0]", "Did you mean: Bread"),
    (lambda d: d["external_agent"][0].update(trigger={"after_subgoal": 5}), "after_subgoal", "below the number"),
    (lambda d: d["external_agent"][0].update(trigger={}), "external_agent[0].trigger", "exactly one"),
    (lambda d: _human_puts_into(d, "fridge_1"), "external_agent[0].actions", "receptacle closed"),
    (lambda d: d.update(colour="red"), "colour", "Extra inputs"),
])
def test_bad_task_gives_one_line_naming_file_and_field(tmp_path, capsys, edit, field, words):
    p = _variant(tmp_path, edit)
    code, _, err = _cli(capsys, "validate", str(p))
    assert code == 2 and len(err.splitlines()) <= 2 and "Traceback" not in err
    line = next(ln for ln in err.splitlines() if ln.startswith("error:"))
    assert str(p) in line and field in line and words in line, line


def test_a_goal_may_name_a_receptacle_category():
    from hitmem_cli.bench.episode import Episode, goal_status
    from hitmem_cli.bench.spec import GoalCondition
    from hitmem_cli.sim.env import DynaEnv

    task = load_task_file(BREAD)
    with DynaEnv(task.scene, render_rgb=False) as env:
        Episode(env, task)  # the human's before_start burst puts the bread on countertop_3
        goals = [GoalCondition(object="bread_1", on=rec) for rec in ("CounterTop", "countertop_3", "countertop_1",
                                                                    "DiningTable")]
        assert goal_status(env, goals) == [True, True, False, False]


def test_malformed_and_cyclic_includes(tmp_path, capsys):
    p = tmp_path / "broken.yaml"
    p.write_text("include: [broken.yaml]\nid: broken\n")
    with pytest.raises(TaskError, match="include: cycle"):
        load_task_file(p)
    p.write_text("id: [unclosed\n")
    with pytest.raises(TaskError, match="malformed YAML"):
        load_task_file(p)


def test_run_expert_writes_rows_summary_and_table(tmp_path, capsys):
    code, out, _ = _cli(capsys, "run", "--method", "expert", "--tasks", str(BREAD), "--out", str(tmp_path),
                        "--instructions", "clear,vague")
    assert code == 0, out
    rows = [json.loads(line) for line in (tmp_path / "episodes.jsonl").read_text().splitlines()]
    assert [r["instruction_level"] for r in rows] == ["clear", "vague"]
    for r in rows:
        assert r["success"] and r["steps"] == r["expert_steps"] == 16 and r["spl"] == 1.0
        assert r["goal_met"] == r["goal_total"] == 1 and r["bursts"][0]["ok"] and r["displacement_seen"]
    assert (tmp_path / "summary.csv").read_text().count("\n") == 1 + 2 * 2 * 4  # 2 levels x 2 groups x 4 metrics
    assert "| expert | 100.00 |" in (tmp_path / "table.md").read_text()
    # the narrow summary: episodes and overall SR / SPL / GCR per method and level, then what they mean
    assert re.search(r"^expert +1 +100\.00 +100\.00 +100\.00 +100\.00$", out, re.M), out
    assert re.search(r"^expert \(vague\) +1 +100\.00", out, re.M) and "SPL: success x expert steps" in out
    code, _, err = _cli(capsys, "run", "--tasks", str(BREAD), "--out", str(tmp_path))
    assert code == 2 and "exists" in err  # no silent overwrite of results


def test_unknown_method_and_tasks(capsys, tmp_path):
    code, _, err = _cli(capsys, "run", "--method", "hitmen", "--tasks", str(BREAD), "--out", str(tmp_path))
    assert code == 2 and "Unknown method 'hitmen'" in err
    code, _, err = _cli(capsys, "run", "--tasks", "kitchen_1_t99", "--out", str(tmp_path))
    assert code == 2 and "unknown task 'kitchen_1_t99'" in err
    assert not (tmp_path / "episodes.jsonl").exists()


def _row(cat, seed, success, met, total, spl):
    return dict(method="m", instruction_level="clear", category=cat, seed=seed, success=success, goal_met=met,
                goal_total=total, spl=spl, spl_exec=spl)


def test_metrics_by_category_and_overall():
    rows = [_row("kitchen", 0, True, 2, 2, 0.5), _row("kitchen", 0, False, 1, 4, 0.0),
            _row("bedroom", 0, True, 1, 1, 1.0), _row("bedroom", 0, False, 0, 1, 0.0)]
    agg = aggregate(rows)
    k, b, o = (agg[("m", "clear", c)] for c in ("kitchen", "bedroom", "overall"))
    assert k["SR"].value == 50 and k["SPL"].value == 25 and k["GCR"].value == pytest.approx(50.0)  # 3 of 6
    assert b["GCR"].value == 50 and o["SR"].value == 50 and o["GCR"].value == pytest.approx(100 * 4 / 8)
    assert o["SPL"].value == pytest.approx(100 * 1.5 / 4)


def test_metrics_interval_over_seeds():
    rows = [_row("kitchen", s, s % 2 == 0, 1, 1, 1.0) for s in range(4)]
    c = aggregate(rows)[("m", "clear", "overall")]["SR"]
    assert c.value == 50 and c.low < 50 < c.high and c.episodes == 4


def test_spl_exec_leaves_the_pre_exploration_out_and_overall_counts_houses():
    from hitmem_cli.bench.metrics import spl_exec

    row = {**_row("kitchen", 0, True, 1, 1, 0.2), "steps": 100, "exploration_steps": 60, "expert_steps": 20}
    old = {k: v for k, v in row.items() if k != "spl_exec"}  # a row made before the field: computed
    assert spl_exec(old) == pytest.approx(0.5)
    house = {**_row("house", 0, False, 0, 1, 0.0), "spl_exec": 0.0}
    o = aggregate([{**row, "spl_exec": 0.5}, house])[("m", "clear", "overall")]
    assert o["SR"].value == 50 and o["SR"].episodes == 2  # the house episode is in Overall
    assert o["SPL"].value == pytest.approx(10) and o["SPL_exec"].value == pytest.approx(25)


def test_the_expert_walks_again_when_the_human_moves_its_target_on_the_way():
    from hitmem_cli.bench.expert import compose_expert
    from hitmem_cli.bench.runner import load_tasks
    from hitmem_cli.sim.env import DynaEnv

    task = load_tasks("smoke_living_room")[0]
    d = task.external_agent[0]
    moved = d.model_copy(update={"trigger": d.trigger.model_copy(update={"before_start": False, "at_step": 1}),
                                 "actions": [("GoToObject", "candle_1"), ("PickupObject", "candle_1"),
                                             ("GoToObject", "dresser_1"), ("PutObject", "dresser_1")]})
    task = task.model_copy(update={"external_agent": [moved]})
    with DynaEnv(task.scene, render_rgb=False) as env:
        blocks, _ = compose_expert(env, task)  # before: ExpertError "PickupObject candle_1: too far"
    assert [a for a, _ in blocks[0]].count("GoToObject") == 2


def _task_copy(tmp_path, task_id: str = "bathroom_1_t1") -> tuple[Path, str]:
    """A committed task file and its include, copied; returns the copy and its original text."""
    import shutil

    from hitmem_cli.bench.spec import resolve_tasks

    (src,) = resolve_tasks(task_id)
    shutil.copy(src.parent / "_common.yaml", tmp_path / "_common.yaml")
    return tmp_path / src.name, src.read_text()


def test_compose_writes_only_the_expert_and_keeps_the_rest_of_the_file(tmp_path, capsys):
    import re

    path, original = _task_copy(tmp_path)
    mine = "# my own notes, kept\n" + original.replace("goal:\n", "goal:  # what must hold\n")
    blank = re.sub(r"expert:.*?\nexpert_steps: \d+\n", "expert: []  # to be composed\nexpert_steps: 0\n", mine,
                   flags=re.S)
    assert blank != mine
    path.write_text(blank)
    with pytest.raises(SystemExit) as e:
        main(["tasks", "compose", str(path)])
    assert e.value.code == 0, capsys.readouterr().err
    # the user's comments and layout as written, the expert as the committed file has it, byte for byte
    assert path.read_text() == mine


def test_compose_names_a_broken_human_script_not_its_symptom(tmp_path, capsys):
    path, original = _task_copy(tmp_path)
    path.write_text(original.replace("[GoToObject, toilet_1], [PutObject, toilet_1]",
                                     "[GoToObject, mirror_1], [PutObject, mirror_1]"))
    with pytest.raises(SystemExit) as e:
        main(["tasks", "compose", str(path)])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1, err
    assert "external_agent[0].actions: PutObject mirror_1: not a receptacle" in err and "held" not in err, err
    assert path.read_text() == original.replace("toilet_1], [PutObject, toilet_1]", "mirror_1], [PutObject, mirror_1]")

