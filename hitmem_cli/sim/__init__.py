"""The simulator: everything that knows ground truth (DESIGN.md). Methods, memory and planning must not import it.

Importing anything from ``sim`` picks the offscreen GL backend first (``gl.py``): MuJoCo and dm_control (which
``sim.mjcf`` composes scenes with) bind a GL backend when they are first imported, a window system unless
``MUJOCO_GL`` says otherwise.
"""

from . import gl

gl.configure()
