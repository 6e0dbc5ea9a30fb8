"""The simulator: everything that knows ground truth (DESIGN.md). Methods, memory and planning must not import it.

Importing this package picks the offscreen GL backend (see ``gl.py``) before MuJoCo is loaded.
"""

from . import gl as _gl

_gl.configure()
