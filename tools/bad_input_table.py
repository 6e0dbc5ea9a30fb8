"""Write docs/bad-input.md: what hitmem answers to bad paths, environment variables and options, as it answers now.

Each case runs the command line in this process (nothing gets far enough to run an episode) inside a scratch
folder holding a file named ``a_file``, and records the exit code and the one line on stderr. The cases mirror
``tests/test_paths_and_env.py`` and ``tests/test_bad_input.py``, which assert the same behaviour.

    .venv/bin/python tools/bad_input_table.py --out docs/bad-input.md
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUNS = ROOT / "tests" / "data" / "report_runs"

# (case, argv, environment); "A_FILE" stands for the file in the scratch folder
CASES = [
    ("run --out an existing file", ["run", "--out", "A_FILE"], {}),
    ("run --out a path under a file", ["run", "--out", "A_FILE/run"], {}),
    ("run --out where nothing can be written", ["run", "--out", "/proc/x"], {}),
    ("scenes render --out a file", ["scenes", "render", "kitchen_1", "--out", "A_FILE"], {}),
    ("scenes export --out under a file", ["scenes", "export", "kitchen_1", "--out", "A_FILE/k.xml"], {}),
    ("scenes export --out a folder", ["scenes", "export", "kitchen_1", "--out", "."], {}),
    ("report --out a file", ["report", str(RUNS), "--out", "A_FILE"], {}),
    ("--cache-dir a file", ["run", "--cache-dir", "A_FILE"], {}),
    ("HITMEM_CACHE_DIR a file (run)", ["run"], {"HITMEM_CACHE_DIR": "A_FILE"}),
    ("HITMEM_CACHE_DIR a file (cache info)", ["cache", "info"], {"HITMEM_CACHE_DIR": "A_FILE"}),
    ("HITMEM_CACHE_MAX_GB not a number", ["run"], {"HITMEM_CACHE_MAX_GB": "lots"}),
    ("MUJOCO_GL not a backend", ["run"], {"MUJOCO_GL": "nonsense"}),
    ("HITMEM_LLM_BASE_URL not a URL", ["run"], {"HITMEM_LLM_BASE_URL": "localhost:8000"}),
    ("--planner llm without an endpoint", ["run", "--method", "hitmem", "--planner", "llm"],
     {"HITMEM_LLM_BASE_URL": "", "OPENAI_BASE_URL": ""}),
    ("--planner llm without a model", ["run", "--method", "hitmem", "--planner", "llm"],
     {"HITMEM_LLM_BASE_URL": "http://127.0.0.1:8000/v1", "HITMEM_LLM_MODEL": ""}),
    ("--llm-cache in a missing folder", ["run", "--method", "hitmem", "--planner", "llm", "--llm-cache",
                                         "missing/llm.jsonl"], {}),
    ("--seeds 0", ["run", "--seeds", "0"], {}),
    ("--workers abc", ["run", "--workers", "abc"], {}),
    ("--size out of range", ["scenes", "render", "kitchen_1", "--out", "r", "--size", "900"], {}),
    ("an unknown option", ["run", "--seed", "1"], {}),
    ("a missing option", ["scenes", "render", "kitchen_1"], {}),
    ("an unknown executor", ["run", "--executor", "spark"], {}),
    ("an unknown method", ["run", "--method", "hitmen"], {}),
    ("an unknown task", ["run", "--tasks", "kitchen_9_t1"], {}),
    ("an unknown suite", ["ablate", "component"], {}),
    ("--resume with a corrupt config.json", ["run", "--out", "CORRUPT", "--resume"], {}),
    ("plan --explain with a planner that cannot explain", ["plan", "--explain", "--planner", "oracle", "--task",
                                                           "smoke_kitchen", "x"], {}),
    ("tasks draft --version not a Dyna version", ["tasks", "draft", "kitchen_1", "--out", "d", "--version", "6"],
     {}),
]


def _run(argv: list[str], env: dict[str, str]) -> tuple[int, str]:
    from hitmem_cli.cli import main

    err = io.StringIO()
    before = dict(os.environ)  # --cache-dir sets HITMEM_CACHE_DIR in this process: undone after each case
    os.environ.update(env)
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
            try:
                main(argv)
                code = 0
            except SystemExit as e:
                code = e.code if isinstance(e.code, int) else 1
    finally:
        os.environ.clear()
        os.environ.update(before)
    lines = err.getvalue().strip().splitlines()
    return code, lines[-1] if lines else ""


def table() -> str:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        cwd = os.getcwd()
        os.chdir(tmp)
        try:
            Path("a_file").write_text("x")
            Path("corrupt").mkdir()
            Path("corrupt/config.json").write_text('{"method": "exp')
            Path("corrupt/episodes.jsonl").write_text("")
            for case, argv, env in CASES:
                argv = [a.replace("A_FILE", "a_file").replace("CORRUPT", "corrupt") for a in argv]
                env = {k: v.replace("A_FILE", "a_file") for k, v in env.items()}
                code, line = _run(argv, env)
                line = line.replace(str(Path.cwd().resolve()) + "/", "")
                shown = " ".join(f"{k}={v or chr(39) * 2}" for k, v in env.items())
                command = " ".join(["hitmem", *[a.replace(str(ROOT) + "/", "") for a in argv]])
                rows.append(f"| {case} | `{(shown + ' ') if shown else ''}{command}` | {code} | "
                            f"`{line.replace(str(ROOT) + '/', '').replace('|', '/')}` |")
        finally:
            os.chdir(cwd)
    head = ("# Bad input: what hitmem answers\n\n"
            "Every bad path, environment variable and option ends the command before any work with one line on "
            "stderr and exit code 2 (a bad scene or task file likewise names its file and field: see README). "
            "Made by `.venv/bin/python tools/bad_input_table.py --out docs/bad-input.md` in a scratch folder with "
            "a file `a_file`; `tests/test_paths_and_env.py` and `tests/test_bad_input.py` assert these cases. A "
            "disk that fills (or stops taking writes) mid-run ends the run the same way, naming the file, the "
            "rows kept and `--resume`; `hitmem report` on a torn or incomplete run warns, and `--strict` makes "
            "that exit 1.\n\n"
            "| case | command | exit | message |\n|---|---|---:|---|\n")
    return head + "\n".join(rows) + "\n"


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, help="write here instead of printing")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT))
    text = table()
    if args.out:
        args.out.write_text(text)
    else:
        print(text, end="")
