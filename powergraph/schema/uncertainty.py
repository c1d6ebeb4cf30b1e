"""Uncertainty blocks (paper section 6).

- On a consumer, ``uncertainty: {alpha: DIST, delta: DIST, enabled: true}``: when the architecture
  is uncertain, the consumer's flow variable I(t) becomes α·I(t) + ΔI, with α and ΔI drawn once
  per Monte Carlo sample; ΔI is in the flow variable's unit. A consumer without a block takes its
  node class's default (``Node.default_uncertainty``); ``enabled: false`` switches the model off
  (the preset's and the class default).
- On a converter (generator, converter, gearbox, pump, PTU), ``uncertainty: {loss: DIST,
  enabled: true}``: the node's losses, whatever its law (constant efficiency, map, loss
  polynomial), are multiplied by a factor λ drawn once per sample: P_in = P_out + λ·P_loss.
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

    alpha: Distribution | None = Field(None, description="factor α on the flow variable (1 if absent)")
    delta: Distribution | None = Field(
        None, description="offset ΔI in the flow variable's unit (A, m3/s, kg/s; 0 if absent)")
    enabled: bool = Field(True, description="false switches this consumer's model off, "
                                            "its preset's and its class default included")


class LossUncertainty(Strict):
    """Factor λ on a converter's losses (component-model uncertainty of η, maps, loss polynomials)."""

    loss: Distribution | None = Field(None, description="factor λ on the losses: "
                                                        "P_in = P_out + λ·P_loss (1 if absent)")
    enabled: bool = Field(True, description="false switches this converter's model off")
