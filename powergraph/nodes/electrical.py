"""Electrical converters: ``generator`` (mechanical → electrical), ``converter`` and ``bus``."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from powergraph.nodes.base import (
    ELECTRICAL,
    MECHANICAL,
    Effort,
    Flow,
    Node,
    SolveContext,
    register,
)
from powergraph.nodes.losses import input_power
from powergraph.schema.efficiency import EfficiencyParams
from powergraph.schema.nodes import FedParams
from powergraph.schema.signals import Signal


class GeneratorParams(FedParams, EfficiencyParams):
    type: Literal["generator"]
    voltage_V: Signal = Field(description="output voltage, V (RMS for AC)")


class ConverterParams(FedParams, EfficiencyParams):
    type: Literal["converter"]
    voltage_V: Signal = Field(description="output voltage, V")


class BusParams(FedParams):
    type: Literal["bus"]


class _VoltageSource(Node):
    """A node that regulates its output voltage and converts power with losses."""

    params: GeneratorParams | ConverterParams

    def output_effort(self, ctx: SolveContext, upstream: Effort) -> Effort:
        return {"voltage_V": ctx.signal((*self.loc, "voltage_V"), self.params.voltage_V).value}

    def backward(self, ctx: SolveContext, output_W: np.ndarray, upstream: Effort) -> Flow:
        flow = input_power(self.params, output_W)
        voltage = self.output_effort(ctx, upstream)["voltage_V"]
        variables = {"current_A": output_W / voltage}
        return Flow(flow.input_W, flow.loss_W, flow.dissipated_W, variables)


@register
class Generator(_VoltageSource):
    """Shaft power → electrical power at ``voltage_V``; P_in (shaft) from P_out by the loss law."""

    type_name = "generator"
    Params = GeneratorParams
    role = "converter"
    input_domain = MECHANICAL
    output_domain = ELECTRICAL


@register
class Converter(_VoltageSource):
    """Electrical power at one voltage → another (TRU, DC/DC, inverter), with losses."""

    type_name = "converter"
    Params = ConverterParams
    role = "converter"
    input_domain = ELECTRICAL
    output_domain = ELECTRICAL


@register
class Bus(Node):
    """Sums its consumers, lossless; the feeding voltage passes through."""

    type_name = "bus"
    Params = BusParams
    role = "converter"
    input_domain = ELECTRICAL
    output_domain = ELECTRICAL

    def backward(self, ctx: SolveContext, output_W: np.ndarray, upstream: Effort) -> Flow:
        variables = {}
        if "voltage_V" in upstream:
            variables["current_A"] = output_W / upstream["voltage_V"]
        return Flow(output_W, variables=variables)
