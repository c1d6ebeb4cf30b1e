"""Uncertainty blocks: ``uncertainty: {alpha: DIST, delta: DIST}`` on a consumer (paper section 6).

When the architecture is uncertain, the consumer's flow variable I(t) becomes α·I(t) + ΔI, with α
and ΔI drawn once per Monte Carlo sample; ΔI is in the flow variable's unit.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, NonNegativeFloat, model_validator

from powergraph.schema.base import Strict


class Normal(Strict):
    """Normal distribution N(mean, std²)."""

    dist: Literal["normal"]
    mean: float
    std: NonNegativeFloat


class Uniform(Strict):
    """Uniform distribution on [low, high]."""

    dist: Literal["uniform"]
    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self) -> Uniform:
        if not self.high > self.low:
            raise ValueError(f"high ({self.high}) must be greater than low ({self.low})")
        return self


class TruncNormal(Strict):
    """Normal distribution N(mean, std²) truncated to [low, high]."""

    dist: Literal["truncnormal"]
    mean: float
    std: NonNegativeFloat
    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self) -> TruncNormal:
        if not self.high > self.low:
            raise ValueError(f"high ({self.high}) must be greater than low ({self.low})")
        if not self.low <= self.mean <= self.high:
            raise ValueError(f"mean ({self.mean}) must lie within [low, high]")
        return self


class LogNormal(Strict):
    """Log-normal distribution: log(X) ~ N(mu, sigma²)."""

    dist: Literal["lognormal"]
    mu: float
    sigma: NonNegativeFloat


Distribution = Annotated[Normal | Uniform | TruncNormal | LogNormal, Field(discriminator="dist")]


class Uncertainty(Strict):
    """Multiplicative (alpha) and additive (delta) uncertainty on a consumer's flow variable."""

    alpha: Distribution | None = None
    delta: Distribution | None = None
