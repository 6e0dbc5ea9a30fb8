"""The simulator: everything that knows ground truth (DESIGN.md). Methods, memory and planning must not import it.

Importing ``sim.camera`` (which anything that renders does) picks the offscreen GL backend first (``gl.py``).
"""
