"""Draft the generalization tasks (the HitMem paper's Table 5) over the generated scenes in ``scenes/generated/``.

The paper tests zero-shot generalization on unseen scenes "with artificial dynamic disturbances by relocating the
target object to an alternative valid receptacle during ego-agent execution". This script writes
``tasks/generalization/<scene>/<scene>_t1..t5.yaml`` for the 8 generated rooms (``gen_<category>_<n>``, made by
``hitmem scenes generate``), each pulling benchmark_version (2: this task set; the Dyna tasks are 1), scene and
category from ``_common.yaml``.

Everything but the disturbance plan is ``tools/gen_dyna_tasks.py``'s, imported: the sub-goal patterns (2-4
sub-goals), the three wordings, the target and receptacle choice, the human's ground-truth script, the expert
composed with ground truth and the instrumented replay that checks every burst did what its kind says. Here every
task has exactly one burst, always mid-task (``after_subgoal: k``, k >= 1, drawn by the Dyna drafter for the
pattern: the object is one the ego handles only in a later sub-goal), moving that target to another receptacle
the vocabulary allows: ``other_carrier`` (an open carrier at least 1.2 m away) for three tasks of each scene,
``closed_receptacle`` (into something shut) for two, the order drawn per scene; a scene where a closed receptacle
cannot be used falls back to ``other_carrier`` and says so. Accepted tasks are written, loaded back, checked
against their scene and replayed: success and ``steps == expert_steps`` are required.

The generated scenes and these tasks are for evaluation only: never tune a method's parameters on them. The
committed YAML files are the task set; re-running this script rewrites them (the same files: fixed seeds).
Usage::

    .venv/bin/python tools/gen_generalization_tasks.py --jobs 2      # all 8 scenes (~2.5 min on 2 cores)
    .venv/bin/python tools/gen_generalization_tasks.py --only gen_kitchen_1   # one scene (~35 s)
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter

import gen_dyna_tasks as dyna  # tools/ is this script's folder; it puts the repository on sys.path

from hitmem_cli.sim.env import DynaEnv

SCENES = [f"gen_{c}_{n}" for c in ("kitchen", "living_room", "bedroom", "bathroom") for n in (1, 2)]
BENCHMARK_VERSION = 2
KINDS = [dyna.OC, dyna.OC, dyna.OC, dyna.CR, dyna.CR]
OUT = dyna.TASKS / "generalization"


def common_yaml(scene: str, category: str) -> str:
    return (f"# Shared fields of the {scene} generalization tasks (paper Table 5; pulled in with include:).\n"
            f"# benchmark_version {BENCHMARK_VERSION} is this task set (the Dyna tasks are 1). The scene is generated "
            "and unseen:\n# evaluation only, never used to tune a method.\n"
            f"benchmark_version: {BENCHMARK_VERSION}\nscene: {scene}\ncategory: {category}\n")


def draw_relocation(env, info, drafters, tid: str, kind: str):
    """One task whose single burst comes after a sub-goal and relocates a later target: the planned kind, then
    with look-alike targets allowed, then as other_carrier."""
    kinds = [kind] + ([dyna.OC] if kind != dyna.OC else [])
    for k in kinds:
        for tier, drafter in enumerate(drafters):
            got = dyna.draw_task(env, info, drafter, tid, k, dyna.AFTER, steps_range=dyna.ROOM_STEPS, common=True,
                                 second=False)
            if got is not None:
                if k != kind or tier:
                    print(f"  {tid}: drafted as {k}{' with look-alike targets allowed' if tier else ''} "
                          f"(planned {kind})", flush=True)
                return got
    raise RuntimeError(f"{tid}: no task could be drafted")


def gen_scene(scene: str) -> list:
    rng = dyna._rng(scene)
    env = DynaEnv(scene, render_rgb=False)
    info = dyna.SceneInfo(env)
    memory = {"objects": Counter(), "tasks": set()}
    drafters = [dyna.Drafter(info, rng, memory=memory), dyna.Drafter(info, rng, dupes=True, memory=memory)]
    out_dir = OUT / scene
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "_common.yaml").write_text(common_yaml(scene, env.scene.spec.category))
    rows = []
    for k, i in enumerate(rng.permutation(len(KINDS)), start=1):
        tid = f"{scene}_t{k}"
        data, draft, tries = draw_relocation(env, info, drafters, tid, KINDS[int(i)])
        path = out_dir / f"{tid}.yaml"
        path.write_text(dyna.dump_task(data, ["_common.yaml"]))
        dyna.verify(env, path, data)
        rows.append(dyna._row(tid, draft, data, tries))
    env.close()
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", action="append", default=[], choices=SCENES, help="a scene to (re)draft; repeatable")
    ap.add_argument("--jobs", type=int, default=1, help="scenes drafted in parallel (results do not depend on it)")
    args = ap.parse_args(argv)
    todo = args.only or SCENES
    t0 = time.perf_counter()
    if args.jobs > 1 and len(todo) > 1:
        from multiprocessing import get_context

        with get_context("spawn").Pool(args.jobs) as pool:
            got = pool.map(gen_scene, todo)
    else:
        got = [gen_scene(s) for s in todo]
    rows = [r for g in got for r in g]
    print(dyna.summary(rows, time.perf_counter() - t0, label="generalization"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
