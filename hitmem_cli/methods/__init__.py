"""Methods: memory + locate/relocate strategies behind one interface.

``retrieval`` holds HitMem's multi-modal context-aware retrieval (paper Algorithm 1) as pure functions over
``hitmem_cli.memory.HierarchicalMemory`` plus the stateful per-target ``HitMemSearch``.

Honesty rule: nothing under ``hitmem_cli/methods/`` imports ``hitmem_cli.sim`` (absolute or relative); a test
(``tests/test_retrieval.py``) parses every file here and enforces it.
"""
