"""HitMem's hierarchical temporal 3D memory: carrier -> carried graph, support edges, decay, fusion, trajectory.

Modules: ``graph`` (MemoryConfig, Node, HierarchicalMemory, UpdateStats), ``support`` (the support score),
``fusion`` (bidirectional ICP matching and merging), ``decay`` (activeness, eta, mapped area). Formulas are in
each module's docstring.

Imports allowed here: numpy, scipy, open3d (lazily, on the first ICP), the standard library, and
``hitmem_cli.perception.types`` (Detection, AgentSighting, Percept; for type checking only: at run time percepts are
duck-typed, so importing the memory loads nothing of perception). Not allowed: anything under
``hitmem_cli.sim`` (the honesty rule: the memory sees the world only through perception; a test enforces it), and
``hitmem_cli.perception.embeddings`` at import time (the carrier embedding and theta_sem come in through
``MemoryConfig`` so that the memory works, and is tested, with synthetic embeddings).
"""

from hitmem_cli.memory.decay import activeness, eta
from hitmem_cli.memory.graph import HierarchicalMemory, MemoryConfig, Node, UpdateStats
from hitmem_cli.memory.support import support_score

__all__ = ["HierarchicalMemory", "MemoryConfig", "Node", "UpdateStats", "activeness", "eta", "support_score"]
