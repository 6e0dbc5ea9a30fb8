"""The simulator: everything that knows ground truth (DESIGN.md). Methods must not import from here."""
