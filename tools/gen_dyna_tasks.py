"""Benchmark v1's drafter, kept runnable where it always was: the code now lives in ``hitmem_cli/bench/draft.py``
(which also backs ``hitmem tasks draft``). ``python tools/gen_dyna_tasks.py [--only SCENE] [--jobs N]`` runs its
``main``; ``import gen_dyna_tasks`` (``tools/gen_generalization_tasks.py`` does) gets that module itself."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from hitmem_cli.bench import draft  # noqa: E402

if __name__ == "__main__":
    sys.exit(draft.main())
sys.modules[__name__] = draft  # importers share the module's globals (VERBOSE, TASKS, ...)
