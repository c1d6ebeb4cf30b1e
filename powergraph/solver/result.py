"""The result of a solve: every node's powers and variables over the time grid."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from powergraph.errors import ModelError
from powergraph.nodes.base import all_finite

Array = np.ndarray


@dataclass
class NodeResult:
    """Time series of one node; arrays have shape ``(*sample_shape, points)``.

    ``input_W`` is what the node draws from its feeders (a source: what it takes in to deliver
    ``output_W``), ``output_W`` what its consumers draw; for converters
    input = output + loss + dissipated (dissipated: surplus power flowing back that the node
    does not pass upstream).
    """

    type: str
    role: str
    input_W: Array
    output_W: Array
    loss_W: Array
    dissipated_W: Array
    # flow and effort variables; some node types form theirs on first access (LazyVariables)
    variables: Mapping[str, Array] = field(default_factory=dict)
    power_variable: str | None = None
    input_domain: str | None = None  # the domain it is fed with (None for a source)
    output_domains: tuple[str, ...] = ()

    @property
    def power_W(self) -> Array:
        """The power of the node: drawn from its feeders; for a source, all it delivers (an
        engine or APU: shaft plus bleed power, the parts being its variables ``shaft_power_W``
        and ``bleed_power_W``)."""
        if self.power_variable is not None:
            return self.variables[self.power_variable]
        return self.output_W if self.role == "source" else self.input_W


@dataclass(frozen=True)
class Violation:
    """A limit exceeded during the flight: a report, not an error."""

    node: str
    kind: str  # "rating", "soc_limit", "unserved"
    message: str
    start_s: float
    stop_s: float
    worst: float


@dataclass
class Result:
    """Nominal (or sampled) solution of an architecture over its time grid."""

    architecture: str
    time: Array
    nodes: dict[str, NodeResult]
    edges: dict[tuple[str, str], Array]
    unserved_W: dict[str, Array] = field(default_factory=dict)
    violations: list[Violation] = field(default_factory=list)
    sample_shape: tuple[int, ...] = ()
    phases: list[tuple[str, float, float]] = field(default_factory=list)  # mission phases

    # ------------------------------------------------------------------ access
    def _node(self, name: str) -> NodeResult:
        try:
            return self.nodes[name]
        except KeyError:
            from powergraph.schema.hints import did_you_mean

            raise ModelError(f"no node '{name}'{did_you_mean(name, self.nodes)}") from None

    def power(self, node: str) -> Array:
        """The power of ``node`` over time, W (drawn from feeders; delivered, for a source)."""
        return np.asarray(self._node(node).power_W)

    def variable(self, node: str, name: str) -> Array:
        """A flow or effort variable of ``node`` (``current_A``, ``soc``, ``fuel_kg_per_s``...)."""
        variables = self._node(node).variables
        if name not in variables:
            from powergraph.schema.hints import did_you_mean

            raise ModelError(f"node '{node}' has no variable '{name}'"
                             f"{did_you_mean(name, variables)} (has: {', '.join(variables)})")
        return np.asarray(variables[name])

    @property
    def engines(self) -> list[str]:
        """The fuel-burning sources (engines, APUs): those reporting ``fuel_kg_per_s``."""
        return [n for n, r in self.nodes.items()
                if r.role == "source" and "fuel_kg_per_s" in r.variables]

    @property
    def sources(self) -> list[str]:
        return [n for n, r in self.nodes.items() if r.role == "source"]

    def fuel_flow_kg_per_s(self, engine: str) -> Array:
        """Extra fuel flow of an engine due to its offtakes, kg/s."""
        return self.variable(engine, "fuel_kg_per_s")

    def fuel_kg(self) -> dict[str, Any]:
        """Extra fuel burnt per engine (and APU) and in total over the flight, kg (trapezoid rule)."""
        out: dict[str, Any] = {}
        for engine in self.engines:
            flow = np.broadcast_to(self.fuel_flow_kg_per_s(engine), (*self.sample_shape,
                                                                      self.time.size))
            burnt = np.trapezoid(flow, self.time, axis=-1)
            if not all_finite(burnt):
                raise ModelError("the fuel burnt by this engine overflows: check its fuel "
                                 "sensitivities", ("nodes", engine))
            out[engine] = _scalar(burnt)
        out["total"] = _scalar(sum((np.asarray(v) for v in out.values()), np.asarray(0.0)))
        return out

    # ------------------------------------------------------------------ criteria
    def criteria(self, window_s: float = 1.0) -> dict[str, dict[str, Any]]:
        """Per node: ``average_W``, ``peak_W`` (max of the moving average over ``window_s``),
        ``max_W``, ``min_W`` and ``energy_J`` (floats, or arrays over samples)."""
        # Criteria are pure array functions of the analysis stage; the import is local so that
        # importing the solver does not pull the analysis stage in.
        from powergraph.analysis.criteria import node_criteria

        shape = (*self.sample_shape, self.time.size)
        out = {}
        with np.errstate(all="ignore"):
            for name in self.nodes:  # node by node: no copy of every series into one array
                power = self.power(name)
                if power.shape != shape:
                    power = np.broadcast_to(power, shape)
                table = {key: _scalar(v) for key, v in
                         node_criteria(self.time, power, window_s).items()}
                if not all(map(all_finite, table.values())):
                    raise ModelError("the criteria of this node overflow (its energy is beyond "
                                     "the range of floating point numbers): check its numbers",
                                     ("nodes", name))
                out[name] = table
        return out

    # ------------------------------------------------------------------ checks
    def energy_balance_W(self) -> Array:
        """Σ source outputs + unserved − Σ consumer inputs − Σ converter losses and surplus, W.

        Zero to round-off at every time step when the solve is consistent.
        """
        shape = (*self.sample_shape, self.time.size)
        total = np.zeros(shape)
        for r in self.nodes.values():
            if r.role == "source":
                total += r.output_W
            elif r.role == "consumer":
                total -= r.input_W
            else:
                total -= np.asarray(r.loss_W) + np.asarray(r.dissipated_W)
        for unserved in self.unserved_W.values():
            total += unserved
        return total


def _scalar(value: Any) -> Any:
    arr = np.asarray(value)
    return float(arr) if arr.ndim == 0 else arr
