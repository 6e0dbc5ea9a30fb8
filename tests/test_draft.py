"""hitmem tasks draft: a task set for a scene, with benchmark v2's properties, reproducible from its seed."""

from __future__ import annotations

import pytest

from hitmem_cli.bench.spec import TASK_ROOT, load_task_file
from hitmem_cli.cli import main


def _draft(capsys, out, *extra) -> int:
    with pytest.raises(SystemExit) as e:
        main(["tasks", "draft", "kitchen_1", "--n", "1", "--seed", "0", "--out", str(out), *extra])
    capsys.readouterr()
    return e.value.code


def test_a_drafted_v2_task_has_the_v2_properties_and_is_the_committed_file(capsys, tmp_path):
    assert _draft(capsys, tmp_path / "a") == 0
    (path,) = sorted((tmp_path / "a" / "kitchen_1").glob("kitchen_1_v3_t*.yaml"))
    task = load_task_file(path)
    assert task.benchmark_version == 3 and 3 <= len(task.subgoals) <= 5 and task.expert_steps >= 36
    assert task.external_agent and task.external_agent[0].trigger.before_start
    with pytest.raises(SystemExit) as e:  # what it wrote passes validate (the expert reaches the goal)
        main(["validate", str(path)])
    assert e.value.code == 0
    # re-drafting changes nothing committed: Dyna v2's first kitchen_1 task is this draft (its seed, its --n 5 run)
    assert (TASK_ROOT / "dyna_v2" / "kitchen_1" / path.name).read_text() == path.read_text()


@pytest.mark.parametrize("argv, field", [(["tasks", "draft", "no_such_scene"], "no_such_scene"),
                                         (["tasks", "draft", "kitchen_1", "--n", "0"], "--n"),
                                         (["tasks", "draft", "kitchen_1", "--version", "2"], "--version")])
def test_draft_bad_input_is_one_line(capsys, tmp_path, argv, field):
    with pytest.raises(SystemExit) as e:
        main([*argv, "--out", str(tmp_path)])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and field in err, err


def test_the_drafter_refuses_a_task_the_nothing_probe_solves():
    """house_6r_2_v5_t3 as first drafted: the human's own move met the goal, so doing nothing succeeded; Dyna v2's
    acceptance (``draft.v2_accept``) now refuses it, and the redrafted task is not solved by doing nothing."""
    from pathlib import Path

    from hitmem_cli.bench.draft import v2_accept
    from hitmem_cli.bench.probes import run_nothing
    from hitmem_cli.sim.env import DynaEnv

    bad = load_task_file(Path(__file__).parent / "data" / "tasks" / "nothing_solved" /
                         "house_6r_2_nothing_solved.yaml")
    env = DynaEnv("house_6r_2", render_rgb=False)
    try:
        assert run_nothing(env, bad).success
        assert v2_accept(env, bad, None, out_of_sight=False) == "solved by doing nothing"
        assert not run_nothing(env, load_task_file(TASK_ROOT / "houses_v5" / "house_6r_2" /
                                                   "house_6r_2_v5_t3.yaml")).success
    finally:
        env.close()
