"""Efficiency and loss descriptions shared by converters, generators, gearboxes and pumps."""

from __future__ import annotations

from pydantic import Field, PositiveFloat, field_validator, model_validator

from powergraph.schema.base import Strict
from powergraph.schema.nodes import LossUncertaintyParams


class EfficiencyMapSpec(Strict):
    """η tabulated over the load fraction P_out / rating_W (linear interpolation, clamped)."""

    load_fraction: list[float] = Field(min_length=2)
    efficiency: list[float] = Field(
        min_length=2, json_schema_extra={"items": {"type": "number", "exclusiveMinimum": 0, "maximum": 1}})

    @model_validator(mode="after")
    def _check(self) -> EfficiencyMapSpec:
        if len(self.load_fraction) != len(self.efficiency):
            raise ValueError(
                f"load_fraction has {len(self.load_fraction)} points but efficiency has "
                f"{len(self.efficiency)}; give one efficiency per load fraction")
        for i in range(1, len(self.load_fraction)):
            if not self.load_fraction[i] > self.load_fraction[i - 1]:
                raise ValueError(f"load_fraction must increase; it does not at index {i}")
        if self.load_fraction[0] < 0:
            raise ValueError("load_fraction must be >= 0")
        for i, eta in enumerate(self.efficiency):
            if not 0 < eta <= 1:
                raise ValueError(f"efficiency[{i}] = {eta} is outside (0, 1]")
        return self


class EfficiencyMap(Strict):
    """``efficiency: {map: {...}}``."""

    map: EfficiencyMapSpec


class Losses(Strict):
    """P_in = P_out + fixed_W + proportional·|P_out| + quadratic_per_W·P_out²."""

    fixed_W: float = Field(0.0, ge=0)
    proportional: float = Field(0.0, ge=0)
    quadratic_per_W: float = Field(0.0, ge=0)


class EfficiencyParams(LossUncertaintyParams):
    """Mix-in for nodes that turn an output power into an input power with losses.

    Exactly one of ``efficiency`` (constant or map) and ``losses`` must be given.
    """

    efficiency: float | EfficiencyMap | None = Field(
        None, description="constant efficiency in (0, 1], or {map: {load_fraction, efficiency}}",
        # the range of the number for editors (the validator below checks it with its message)
        json_schema_extra={"exclusiveMinimum": 0, "maximum": 1})
    losses: Losses | None = None
    rating_W: PositiveFloat | None = Field(None, description="rated output power, W")
    bidirectional: bool = Field(
        False, description="pass power flowing back (P_out < 0) upstream; otherwise dissipate it")

    @field_validator("efficiency")
    @classmethod
    def _in_range(cls, value: float | EfficiencyMap | None) -> float | EfficiencyMap | None:
        if isinstance(value, float) and not 0 < value <= 1:
            raise ValueError(f"efficiency = {value} is outside (0, 1]")
        return value

    @model_validator(mode="after")
    def _one_law(self) -> EfficiencyParams:
        if self.efficiency is None and self.losses is None:
            raise ValueError("give either 'efficiency' (e.g. efficiency: 0.95) or 'losses'")
        if self.efficiency is not None and self.losses is not None:
            raise ValueError("give either 'efficiency' or 'losses', not both")
        if isinstance(self.efficiency, EfficiencyMap) and self.rating_W is None:
            raise ValueError("an efficiency map needs 'rating_W' (the load fraction is P_out/rating_W)")
        return self
