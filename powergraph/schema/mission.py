"""Missions: the flight as phases (taxi, take-off, climb, cruise...) with altitude and Mach.

An architecture names one with ``mission:`` (inline, or a file ``format: powergraph-mission/1``).
Its phases give the time grid's end when ``time.stop_s`` is left out, the ambient conditions
(ISA at the phase's altitude) and the ``{phase: {...}}`` signals, so that a two-hour flight needs
no hand-made per-second profile::

    mission:
      phases:
        - {name: taxi_out, duration_s: 600}
        - {name: climb, duration_s: 1500, altitude_m: [0, 10668], mach: [0.3, 0.78]}
        - {name: cruise, duration_s: 3600, altitude_m: 10668, mach: 0.78}
"""

from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import Field, PositiveFloat, StringConstraints, model_validator

from powergraph.schema.base import Strict
from powergraph.schema.nodes import NODE_NAME_PATTERN

MISSION_FORMAT = "powergraph-mission/1"

PhaseName = Annotated[str, StringConstraints(pattern=NODE_NAME_PATTERN)]
Ramp = float | Annotated[list[float], Field(min_length=2, max_length=2)]


class Phase(Strict):
    """One phase: a duration, and altitude and Mach constant or ramped linearly [start, end]."""

    name: PhaseName
    duration_s: PositiveFloat
    altitude_m: Ramp = Field(0.0, description="pressure altitude, m: a value or [start, end]")
    mach: Ramp = Field(0.0, description="flight Mach number: a value or [start, end]")

    def span(self, key: str) -> tuple[float, float]:
        value = getattr(self, key)
        return (value[0], value[1]) if isinstance(value, list) else (value, value)


class Mission(Strict):
    """The phases of a flight, in order, starting at the architecture's ``time.start_s``."""

    description: str = ""
    phases: list[Phase] = Field(min_length=1)

    @model_validator(mode="after")
    def _unique(self) -> Mission:
        seen: set[str] = set()
        for phase in self.phases:
            if phase.name in seen:
                raise ValueError(f"phase '{phase.name}' is given twice; phase names are unique")
            seen.add(phase.name)
        return self

    @property
    def duration_s(self) -> float:
        return float(sum(p.duration_s for p in self.phases))

    def boundaries(self, start_s: float = 0.0) -> list[tuple[str, float, float]]:
        """(name, start, stop) of every phase, s."""
        out = []
        t = start_s
        for phase in self.phases:
            out.append((phase.name, t, t + phase.duration_s))
            t += phase.duration_s
        return out

    def profile(self, key: str, time_s: np.ndarray, start_s: float = 0.0) -> np.ndarray:
        """``altitude_m`` or ``mach`` over time: linear within each phase, held after the end."""
        knots_t: list[float] = []
        knots_v: list[float] = []
        for phase, (_, t0, t1) in zip(self.phases, self.boundaries(start_s), strict=True):
            v0, v1 = phase.span(key)
            knots_t += [t0, t1]
            knots_v += [v0, v1]
        return np.interp(time_s, knots_t, knots_v)
