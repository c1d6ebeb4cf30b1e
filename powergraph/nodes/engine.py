"""``engine``: a source of shaft power; its offtake (and bleed) costs extra fuel."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat

from powergraph.nodes.base import MECHANICAL, Effort, Flow, Node, SolveContext, register
from powergraph.nodes.laws.engine import fuel_flow_kg_per_s
from powergraph.schema.nodes import NodeParams
from powergraph.schema.signals import Signal


class EngineParams(NodeParams):
    type: Literal["engine"]
    shaft_sfc_kg_per_kWh: NonNegativeFloat = Field(
        description="extra fuel per shaft energy taken off, kg/kWh")
    bleed_fuel_ratio: NonNegativeFloat = Field(
        0.0, description="extra fuel mass flow per bleed mass flow, (kg/s)/(kg/s)")
    speed_rad_per_s: Signal | None = Field(
        None, description="offtake shaft speed, rad/s (needed by nodes that use shaft speed)")


@register
class Engine(Node):
    """Shaft power offtake P(t) → extra fuel flow ṁ_f = sfc·P/3.6e6 + r_b·ṁ_bleed."""

    type_name = "engine"
    Params = EngineParams
    role = "source"
    output_domain = MECHANICAL
    params: EngineParams

    def output_effort(self, ctx: SolveContext, upstream: Effort) -> Effort:
        if self.params.speed_rad_per_s is None:
            return {}
        speed = ctx.signal((*self.loc, "speed_rad_per_s"), self.params.speed_rad_per_s).value
        return {"speed_rad_per_s": speed}

    def backward(self, ctx: SolveContext, output_W: np.ndarray, upstream: Effort) -> Flow:
        fuel = fuel_flow_kg_per_s(output_W, self.params.shaft_sfc_kg_per_kWh,
                                  0.0, self.params.bleed_fuel_ratio)
        variables = {"fuel_kg_per_s": np.broadcast_to(fuel, ctx.shape)}
        speed = self.output_effort(ctx, upstream).get("speed_rad_per_s")
        if speed is not None:
            with np.errstate(divide="ignore", invalid="ignore"):
                variables["torque_Nm"] = np.where(speed != 0, output_W / speed, 0.0)
        return Flow(input_W=output_W, variables=variables)
