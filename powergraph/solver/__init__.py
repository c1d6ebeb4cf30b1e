"""Graph, time loop and integration: validated architecture → :class:`Result`."""

from powergraph.solver.graph import build_graph
from powergraph.solver.result import NodeResult, Result, Violation
from powergraph.solver.solve import Network, solve

__all__ = ["Network", "NodeResult", "Result", "Violation", "build_graph", "solve"]
