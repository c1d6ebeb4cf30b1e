"""``engine``: a source of shaft power and bleed air; its offtakes cost extra fuel."""

from __future__ import annotations

from typing import Any, ClassVar, Literal

import numpy as np
from pydantic import Field, field_validator

from powergraph.errors import ModelError
from powergraph.nodes.base import (
    MECHANICAL,
    PNEUMATIC,
    Array,
    Effort,
    Flow,
    Node,
    SolveContext,
    all_finite,
    as_array,
    register,
)
from powergraph.nodes.laws.atmosphere import CP_AIR
from powergraph.nodes.laws.engine import fuel_flow_kg_per_s
from powergraph.schema.nodes import NodeParams
from powergraph.schema.signals import Signal

FUEL_OVERFLOW = ("the fuel flow is not finite (an overflow): check the fuel sensitivities "
                 "shaft_sfc_kg_per_kWh and bleed_fuel_ratio")


class EngineParams(NodeParams):
    type: Literal["engine"]
    shaft_sfc_kg_per_kWh: Signal = Field(
        description="extra fuel per shaft energy taken off, kg/kWh (a signal: e.g. by phase)")
    bleed_fuel_ratio: Signal = Field(
        0.0, description="extra fuel mass flow per bleed mass flow, (kg/s)/(kg/s)")
    tsfc_kg_per_N_s: Signal | None = Field(
        None, description="thrust-specific fuel consumption, kg/(N·s) (a signal: e.g. by "
                          "phase): prices the systems' drag and mass (fuel_penalty_kg)")
    speed_rad_per_s: Signal | None = Field(
        None, description="offtake shaft speed, rad/s (needed by nodes that use shaft speed)")
    bleed_pressure_Pa: Signal | None = Field(
        None, description="bleed port pressure (absolute), Pa; needed when bleed air is drawn")
    bleed_temperature_K: Signal | None = Field(
        None, description="bleed port temperature, K; needed when bleed air is drawn")

    @field_validator("shaft_sfc_kg_per_kWh", "bleed_fuel_ratio", "tsfc_kg_per_N_s")
    @classmethod
    def _non_negative(cls, value: Any) -> Any:
        if isinstance(value, (int, float)) and value < 0:
            raise ValueError(f"a fuel sensitivity must be >= 0, not {value}")
        return value


@register
class Engine(Node):
    """Shaft offtake P and bleed ṁ → extra fuel ṁ_f = sfc·P/3.6e6 + r_b·ṁ_bleed.

    With ``tsfc_kg_per_N_s`` and the architecture's ``aircraft:``, the solver adds the fuel for
    the systems' drag and mass (:mod:`powergraph.solver.penalties`) to ``fuel_kg_per_s``; the
    causes are the variables ``shaft_fuel_kg_per_s``, ``bleed_fuel_kg_per_s`` (and
    ``drag_fuel_kg_per_s``, ``mass_fuel_kg_per_s``, ``thrust_N`` when priced).

    Two output ports: the shaft (mechanical) and the bleed port (pneumatic, whose power is the
    enthalpy flow above ambient ṁ·c_p·(T_bleed − T_ambient)). The node's power is its shaft
    power offtake.
    """

    type_name = "engine"
    Params = EngineParams
    role = "source"
    output_domain = (MECHANICAL, PNEUMATIC)
    power_variable: ClassVar[str | None] = "shaft_power_W"
    params: EngineParams

    def _bleed(self, ctx: SolveContext) -> Effort:
        p = self.params
        if p.bleed_pressure_Pa is None or p.bleed_temperature_K is None:
            return {}
        pressure = ctx.signal((*self.loc, "bleed_pressure_Pa"), p.bleed_pressure_Pa).value
        temperature = ctx.signal((*self.loc, "bleed_temperature_K"), p.bleed_temperature_K).value
        work = CP_AIR * (temperature - ctx.ambient().temperature_K)
        if np.any(work <= 0):
            raise ModelError("the bleed temperature must exceed the ambient temperature",
                             (*self.loc, "bleed_temperature_K"))
        return {"pressure_Pa": pressure, "temperature_K": temperature,
                "specific_work_J_per_kg": work}

    def output_effort(self, ctx: SolveContext, upstream: Effort) -> Effort:
        effort = self._bleed(ctx)
        if self.params.speed_rad_per_s is not None:
            effort["speed_rad_per_s"] = ctx.signal((*self.loc, "speed_rad_per_s"),
                                                   self.params.speed_rad_per_s).value
        return effort

    def backward(self, ctx: SolveContext, output_W: Array, upstream: Effort) -> Flow:
        return self.backward_domains(ctx, {MECHANICAL: output_W}, output_W, upstream)

    def backward_domains(self, ctx: SolveContext, outputs_W: dict[str, Array], total_W: Array,
                         upstream: Effort) -> Flow:
        p = self.params
        zero = np.broadcast_to(0.0, ctx.shape)
        shaft = outputs_W.get(MECHANICAL, zero)
        bleed_power = outputs_W.get(PNEUMATIC)
        variables: dict[str, Array] = {"shaft_power_W": as_array(ctx, shaft)}
        bleed_flow: Array | float = 0.0
        if bleed_power is not None:
            bleed = self._bleed(ctx)
            if not bleed:
                raise ModelError("bleed air is drawn from this engine: give bleed_pressure_Pa and "
                                 "bleed_temperature_K", self.loc)
            bleed_flow = bleed_power / bleed["specific_work_J_per_kg"]
            variables["bleed_power_W"] = as_array(ctx, bleed_power)
            variables["bleed_kg_per_s"] = as_array(ctx, bleed_flow)
        sfc = ctx.signal((*self.loc, "shaft_sfc_kg_per_kWh"), p.shaft_sfc_kg_per_kWh).value
        ratio = ctx.signal((*self.loc, "bleed_fuel_ratio"), p.bleed_fuel_ratio).value
        if np.any(np.asarray(sfc) < 0) or np.any(np.asarray(ratio) < 0):
            raise ModelError("fuel sensitivities must be >= 0", self.loc)
        fuel = fuel_flow_kg_per_s(shaft, sfc, bleed_flow, ratio)
        if not all_finite(fuel):
            raise ModelError(FUEL_OVERFLOW, self.loc)
        variables["fuel_kg_per_s"] = as_array(ctx, fuel)
        # the causes (powergraph.solver.penalties adds drag and mass to fuel_kg_per_s)
        variables["shaft_fuel_kg_per_s"] = as_array(ctx, fuel_flow_kg_per_s(shaft, sfc))
        variables["bleed_fuel_kg_per_s"] = as_array(ctx, fuel_flow_kg_per_s(0.0, 0.0, bleed_flow,
                                                                            ratio))
        if p.speed_rad_per_s is not None:
            speed = ctx.signal((*self.loc, "speed_rad_per_s"), p.speed_rad_per_s).value
            with np.errstate(divide="ignore", invalid="ignore"):
                variables["torque_Nm"] = as_array(ctx, np.where(speed != 0, shaft / speed, 0.0))
        return Flow(input_W=total_W, variables=variables)
