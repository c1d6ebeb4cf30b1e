"""Distribution: ``cable`` (resistive feeder) and ``contactor`` (a switch over time).

Reconfiguration
---------------
Two ways to change who feeds what during a flight:

1. **Time-varying shares** (the solver's own mechanism, energy-conserving): a node fed by several
   feeders gives each a share signal, e.g. a bus tie after a generator failure at t = 1800 s::

       ac_bus_1:
         type: bus
         from:
           gen_1: {table: {time_s: [0, 1800, 7200], value: [1, 0, 0]}, interpolation: hold}
           bus_tie: {table: {time_s: [0, 1800, 7200], value: [0, 1, 1]}, interpolation: hold}

   The shares must sum to 1 at every time (checked). Use ``interpolation: hold`` (or ``linear``
   for a gradual transfer); the cubic default overshoots between 0/1 steps.

2. **A contactor** (``closed: signal``): where open it passes nothing upstream, so the demand of
   everything behind it is *unserved*. It reports that power as the variable ``unserved_W`` and
   as unserved demand (a violation of kind "unserved"), so that input = output + loss +
   dissipated − unserved and
   the network's energy balance close exactly.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, model_validator

from powergraph.errors import ModelError
from powergraph.nodes.base import (
    ELECTRICAL,
    ELECTRICAL_AC,
    SAME_AS_INPUT,
    Effort,
    Flow,
    Node,
    SolveContext,
    as_array,
    register,
    voltage_of,
)
from powergraph.nodes.laws.distribution import cable_flow, cable_resistance
from powergraph.schema.nodes import FedParams
from powergraph.schema.signals import Signal

CLOSED_THRESHOLD = 0.5  # a contactor is closed where its `closed` signal is >= 0.5


class CableParams(FedParams):
    type: Literal["cable"]
    resistance_ohm: NonNegativeFloat | None = Field(
        None, description="resistance, Ω: the loop (feed + return) for DC and single-phase AC, "
                          "one phase conductor for phases: 3")
    length_m: PositiveFloat | None = Field(
        None, description="conductor path length, m (with resistance_ohm_per_m)")
    resistance_ohm_per_m: NonNegativeFloat | None = Field(
        None, description="resistance per metre of conductor path, Ω/m (with length_m)")
    phases: Literal[1, 3] = Field(
        1, description="1: DC or single-phase AC; 3: balanced three-phase AC (feeder voltage "
                       "line-to-neutral, loss 3·R·I² with the line current)")
    max_drop_fraction: float = Field(
        0.05, gt=0, lt=1, description="voltage drop / source voltage above which the cable is "
                                      "flagged (variable drop_exceeded)")
    rating_W: PositiveFloat | None = Field(None, description="rated output power, W")

    @model_validator(mode="after")
    def _resistance(self) -> CableParams:
        cable_resistance(self.resistance_ohm, self.length_m, self.resistance_ohm_per_m)
        return self

    @property
    def total_resistance_ohm(self) -> float:
        return cable_resistance(self.resistance_ohm, self.length_m, self.resistance_ohm_per_m)


class ContactorParams(FedParams):
    type: Literal["contactor"]
    closed: Signal = Field(
        1.0, description="1 closed, 0 open (closed where >= 0.5); e.g. a table with "
                         "interpolation: hold")


@register
class Cable(Node):
    """Resistive feeder: P_out = m·(V·I − R·I²) solved for I; loss m·R·I², drop R·I.

    V is the source-end voltage (the feeder's effort); the consumers behind the cable see the
    load-end voltage V − R·I, found by the network's voltage solve
    (:mod:`powergraph.solver.voltages`). Variables: ``current_A`` (line current),
    ``voltage_drop_V``, ``load_voltage_V``, ``drop_fraction`` and ``drop_exceeded`` (1 where
    the drop exceeds ``max_drop_fraction`` of V). ``phases: 3`` accepts AC feeders only. A
    demand above m·V²/(4R) at the solution is a voltage collapse: a located error with its time.
    """

    type_name = "cable"
    Params = CableParams
    role = "converter"
    input_domain = ELECTRICAL
    output_domain = SAME_AS_INPUT
    params: CableParams

    def input_domains(self) -> tuple[str, ...]:
        return (ELECTRICAL_AC,) if self.params.phases == 3 else ELECTRICAL

    drops_voltage = True

    def load_voltage(self, upstream: Effort, flow: Flow) -> np.ndarray:
        """V − R·I: the voltage the consumers behind the cable see, given its last flow."""
        return np.asarray(voltage_of(self, upstream) - flow.variables["voltage_drop_V"])

    def check_solution(self, ctx: SolveContext, output_W: np.ndarray, upstream: Effort) -> None:
        """A located error where the solved demand exceeds what the cable can carry."""
        p = self.params
        voltage = np.asarray(voltage_of(self, upstream), dtype=float)
        r = p.total_resistance_ohm
        most = p.phases * voltage * voltage / (4.0 * r) if r > 0 else np.inf
        over = np.broadcast_to(np.asarray(output_W) > most, ctx.shape)
        if np.any(over):
            k = np.unravel_index(int(np.argmax(over)), over.shape)
            demand = float(np.broadcast_to(output_W, ctx.shape)[k])
            limit = float(np.broadcast_to(most, ctx.shape)[k])
            raise ModelError(
                f"voltage collapse at t = {ctx.time_s[k[-1]]:g} s: the cable cannot deliver "
                f"{demand:.6g} W at its load end: at most m·V²/(4R) = {limit:.6g} W (half the "
                "voltage dropped in the cable); use a thicker or shorter cable, or less load",
                self.loc)

    def backward(self, ctx: SolveContext, output_W: np.ndarray, upstream: Effort) -> Flow:
        p = self.params
        voltage = voltage_of(self, upstream)
        flow = cable_flow(output_W, voltage, p.total_resistance_ohm, p.phases, limit=True)
        exceeded = np.abs(flow.drop_fraction) > p.max_drop_fraction
        variables = {
            "current_A": as_array(ctx, flow.current_A),
            "voltage_drop_V": as_array(ctx, flow.voltage_drop_V),
            "load_voltage_V": as_array(ctx, flow.load_voltage_V),
            "drop_fraction": as_array(ctx, flow.drop_fraction),
            "drop_exceeded": as_array(ctx, exceeded.astype(float)),
        }
        return Flow(as_array(ctx, flow.input_W), as_array(ctx, flow.loss_W), variables=variables)


@register
class Contactor(Node):
    """Ideal switch: passes its consumers' demand where closed, nothing where open.

    Where open, the demand behind it is not served: it is reported as the variable
    ``unserved_W``, collected by the solver as unserved demand (reported as a violation).
    Variables: ``closed`` (0/1), ``unserved_W``, ``current_A``. Lossless (add a ``cable`` for
    contact and wiring resistance).
    """

    type_name = "contactor"
    Params = ContactorParams
    role = "converter"
    input_domain = ELECTRICAL
    output_domain = SAME_AS_INPUT
    params: ContactorParams

    def backward(self, ctx: SolveContext, output_W: np.ndarray, upstream: Effort) -> Flow:
        closed = ctx.signal((*self.loc, "closed"), self.params.closed).value >= CLOSED_THRESHOLD
        passed = np.where(closed, output_W, 0.0)
        unserved = np.where(closed, 0.0, output_W)
        variables = {"closed": as_array(ctx, closed.astype(float)),
                     "unserved_W": as_array(ctx, unserved)}
        if "voltage_V" in upstream:
            variables["current_A"] = as_array(ctx, passed / upstream["voltage_V"])
        return Flow(as_array(ctx, passed), variables=variables, unserved_W=as_array(ctx, unserved))
