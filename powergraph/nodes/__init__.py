"""Physics: pure laws (:mod:`powergraph.nodes.laws`) and one thin class per node type."""

from powergraph.nodes import (  # noqa: F401  (registers)
    apu,
    battery,
    consumers,
    distribution,
    electrical,
    electrical_loads,
    engine,
    fmu,
    gearbox,
    hydraulic,
    pneumatic,
    thermal,
)
from powergraph.nodes.base import NODE_TYPES, Flow, Node, SolveContext, register

__all__ = ["NODE_TYPES", "Flow", "Node", "SolveContext", "register"]
